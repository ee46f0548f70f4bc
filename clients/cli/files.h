// Reading input documents and writing output files for the CLI.
#pragma once

#include <string>

#include <mirsplan/api/documents.h>

namespace mirsplan::cli {

// Reads and parses a JSON file; unreadable files and syntax errors become a
// ValidationError (pointer "") naming the file.
api::json read_json_file(const std::string& path);
// The file's bytes; an unreadable file is the same ValidationError.
std::string read_text_file(const std::string& path);

// Writes `text` to `path` through a temporary file and a rename, so a failed
// run never leaves a partial file behind. Throws std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& text);

// Writes a document to --out, or to stdout when `path` is empty.
void emit_document(const std::string& path, const api::json& doc);
// The same for a document already written as text (a newline is added).
void emit_text(const std::string& path, std::string text);

// Prints "mirsplan: <what> is invalid:" and every error, for exit code 2.
void print_validation_errors(const std::string& what, const api::ValidationError& e);

}  // namespace mirsplan::cli
