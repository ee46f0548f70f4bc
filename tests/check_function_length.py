#!/usr/bin/env python3
"""No function longer than a screenful: every C++ function body of the given
folders is measured, and each one over the limit is listed as file:line.

    tests/check_function_length.py [--max-lines N] [--dirs DIR ...]

The DIRs are relative to the repository (default: core api server). A function's
length is its last line's number minus its signature's first line's (what
`cell_parts` at 147 lines meant in issue 27). Long functions are hard to
review and to test one stage at a time; a stage with a name of its own says
what it does.

The parse is a brace matcher, not a compiler: comments, string and character
literals and preprocessor lines are blanked out (newlines kept), and a `{` at
namespace or class scope opens a function body when its head (the text since
the last `;`, `{` or `}` at that scope) has a parenthesis and no `=` before
it, and names no class, struct, union, enum or namespace. Lambdas and local
classes count towards the function that holds them.
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_DIRS = ("core", "api", "server")
SCOPE_KEYWORD = re.compile(r"\b(namespace|class|struct|union|enum|extern)\b")
QUALIFIERS = ("const", "noexcept", "override", "final", "mutable", "volatile", "try")
ACCESS_LABEL = re.compile(r"^\s*(public|private|protected)\s*:(?!:)")


def blank(match):
    return re.sub(r"[^\n]", " ", match.group(0))


def strip_code(text):
    """Comments, literals and preprocessor lines as spaces, so that only the
    code's own braces and parentheses are left; line numbers are kept."""
    token = re.compile(
        r'R"(?P<delim>[^()\\\s]{0,16})\(.*?\)(?P=delim)"'  # raw string
        r"|//[^\n]*"  # line comment
        r"|/\*.*?\*/"  # block comment
        r'|"(?:\\.|[^"\\\n])*"'  # string
        r"|'(?:\\.|[^'\\\n])+'"  # character
        r"|^[ \t]*#(?:\\\n|[^\n])*",  # preprocessor line with its continuations
        re.S | re.M)
    # A digit separator (1'000) is not a character literal.
    text = re.sub(r"(?<=[0-9a-fA-F])'(?=[0-9a-fA-F])", " ", text)
    return token.sub(blank, text)


def without_templates(head):
    """The head with `template <...>` parameter lists removed."""
    out, i = [], 0
    while True:
        m = re.compile(r"\btemplate\s*<").search(head, i)
        if not m:
            out.append(head[i:])
            return "".join(out)
        out.append(head[i:m.start()])
        depth, j = 1, m.end()
        while j < len(head) and depth:
            depth += {"<": 1, ">": -1}.get(head[j], 0)
            j += 1
        i = j


def opens_function(head):
    head = ACCESS_LABEL.sub("", without_templates(head))
    paren = head.find("(")
    if paren < 0:
        return False
    before = head[:paren]
    if SCOPE_KEYWORD.search(before):
        return False
    # `x = {...}` and `f = [](...) {...}` are initialisers; `operator=(` is a function.
    if "=" in re.sub(r"\boperator\s*\S+\s*$", "", before):
        return False
    # A signature ends with its parameters, a constructor's initialisers, or
    # qualifiers and a return type after them; `std::array<T, f()> a{}` does not.
    end = re.sub(r"\s*->[^()]*$", "", head.rstrip())
    while True:
        shorter = re.sub(r"(\b(" + "|".join(QUALIFIERS) + r")\b|&&?)\s*$", "", end).rstrip()
        if shorter == end:
            return end.endswith((")", "}"))
        end = shorter


def initialises_member(head):
    """A `{` after `X(...) : a_`: a member's brace initialiser, not a body."""
    last = re.search(r"(\w+)\s*$", head)
    return (last is not None and last.group(1) not in QUALIFIERS and
            re.search(r"\)\s*:(?!:)", head) is not None)


def functions(text):
    """(first line, last line, name) of each function defined in `text`."""
    code = strip_code(text)
    found = []
    # Each open brace: its kind, and for a function its head's first line.
    stack = []
    head_start = 0  # where the current head (at namespace or class scope) starts
    parens = 0
    in_body = 0  # depth inside the outermost function body (0: not in one)
    in_initialiser = 0  # depth inside a member's brace initialiser
    for i, ch in enumerate(code):
        if in_initialiser:
            in_initialiser += {"{": 1, "}": -1}.get(ch, 0)
            continue
        if in_body:
            if ch == "{":
                in_body += 1
            elif ch == "}":
                in_body -= 1
                if not in_body:
                    first, name = stack.pop()
                    found.append((first, code.count("\n", 0, i) + 1, name))
                    head_start = i + 1
            continue
        if ch == "(":
            parens += 1
        elif ch == ")":
            parens = max(parens - 1, 0)
        elif ch == ";" and not parens:
            head_start = i + 1
        elif ch == "{" and not parens:
            head = code[head_start:i]
            if initialises_member(head):
                in_initialiser = 1
            elif opens_function(head):
                offset = len(head) - len(ACCESS_LABEL.sub("", head).lstrip())
                first = code.count("\n", 0, head_start + offset) + 1
                name = (re.search(r"([~\w:]*operator\s*(?:\(\)|[^\s(]+))\s*\(", head) or
                        re.search(r"([~\w:]+)\s*\(", head))
                stack.append((first, name.group(1) if name else "?"))
                in_body = 1
            else:
                stack.append((None, None))
            head_start = i + 1
        elif ch == "}" and not parens:
            if stack:
                stack.pop()
            head_start = i + 1
    return found


def sources(folder):
    for base, _, names in sorted(os.walk(os.path.join(ROOT, folder))):
        for name in sorted(names):
            if name.endswith((".h", ".hpp", ".cpp", ".cc")):
                yield os.path.join(base, name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--max-lines", type=int, default=80)
    parser.add_argument("--dirs", nargs="+", default=list(DEFAULT_DIRS),
                        help="folders to check, relative to the repository")
    args = parser.parse_args()
    offenders = []
    for folder in args.dirs:
        if not os.path.isdir(os.path.join(ROOT, folder)):
            sys.exit(f"no such folder: {folder}")
        for path in sources(folder):
            with open(path, encoding="utf-8") as f:
                text = f.read()
            for first, last, name in functions(text):
                if last - first > args.max_lines:
                    offenders.append((os.path.relpath(path, ROOT), first, last - first, name))
    for path, line, length, name in offenders:
        print(f"{path}:{line}: {name} is {length} lines (at most {args.max_lines})")
    print(f"function length: {len(offenders)} function(s) over {args.max_lines} lines "
          f"in {', '.join(args.dirs)}")
    return 1 if offenders else 0


if __name__ == "__main__":
    sys.exit(main())
