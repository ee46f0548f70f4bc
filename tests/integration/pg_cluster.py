"""A throwaway PostgreSQL cluster for the tests, from Debian's postgresql package.

initdb and pg_ctl run as an unprivileged user (the package's `postgres` when the
tests run as root: PostgreSQL refuses root), with the data and the socket in a
temporary folder and TCP on a free loopback port; stop() removes it all.

As a script it wraps a command: the cluster is up while it runs, and
MIRSPLAN_TEST_DATABASE names its maintenance database:

    python3 pg_cluster.py -- COMMAND [ARGS...]
"""

import glob
import os
import pwd
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import uuid


def _bin(name):
    found = sorted(glob.glob("/usr/lib/postgresql/*/bin/" + name))
    if not found:
        raise RuntimeError("PostgreSQL's %s is not installed (Debian package postgresql)" % name)
    return found[-1]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class PgCluster:
    def __init__(self):
        self.root = tempfile.mkdtemp(prefix="mirsplan-pg-")
        os.chmod(self.root, 0o755)
        self.data = os.path.join(self.root, "data")
        self.socket_dir = os.path.join(self.root, "socket")
        self.log = os.path.join(self.root, "postgres.log")
        self.port = _free_port()
        self.user = None
        self.running = False
        if os.geteuid() == 0:
            self.user = pwd.getpwnam("postgres")
        os.mkdir(self.socket_dir)
        open(self.log, "w").close()
        if self.user:
            for path in (self.root, self.socket_dir, self.log):
                os.chown(path, self.user.pw_uid, self.user.pw_gid)
        self._run([_bin("initdb"), "-D", self.data, "-U", "mirsplan", "--auth=trust",
                   "--encoding=UTF8", "--locale=C.UTF-8"])
        with open(os.path.join(self.data, "postgresql.conf"), "a") as conf:
            conf.write("listen_addresses = '127.0.0.1'\nport = %d\nunix_socket_directories = '%s'\n"
                       "fsync = off\nsynchronous_commit = off\nfull_page_writes = off\n"
                       "max_connections = 200\n" % (self.port, self.socket_dir))

    def _run(self, argv, check=True):
        if self.user:
            argv = ["runuser", "-u", self.user.pw_name, "--"] + argv
        return subprocess.run(argv, check=check, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, cwd=self.root)

    def start(self):
        done = self._run([_bin("pg_ctl"), "-D", self.data, "-l", self.log, "-w", "-t", "60", "start"],
                         check=False)
        if done.returncode != 0:
            raise RuntimeError("pg_ctl start failed:\n%s\n%s" % (done.stdout, self.log_tail()))
        self.running = True

    def stop(self, mode="fast"):
        if self.running:
            self._run([_bin("pg_ctl"), "-D", self.data, "-m", mode, "-w", "stop"], check=False)
            self.running = False

    def remove(self):
        self.stop("immediate")
        shutil.rmtree(self.root, ignore_errors=True)

    def log_tail(self, n=30):
        try:
            with open(self.log) as f:
                return "".join(f.readlines()[-n:])
        except OSError:
            return ""

    def url(self, database="postgres"):
        return "postgresql://mirsplan@127.0.0.1:%d/%s" % (self.port, database)

    def psql(self, sql, database="postgres"):
        """Runs SQL and returns its rows as lists of strings (unaligned, tab-separated)."""
        done = subprocess.run([_bin("psql"), "-X", "-q", "-A", "-t", "-F", "\t", "-v", "ON_ERROR_STOP=1",
                               "-d", self.url(database), "-c", sql],
                              check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        return [line.split("\t") for line in done.stdout.splitlines() if line]

    def create_database(self):
        name = "mirsplan_" + uuid.uuid4().hex[:12]
        self.psql("CREATE DATABASE " + name)
        return name


def database_for(server_url, key, _made={}):
    """A fresh database on the server MIRSPLAN_TEST_DATABASE names, one per `key`
    (a test's data dir: a restart with the same data dir finds the same database)."""
    if key not in _made:
        name = "mirsplan_" + uuid.uuid4().hex[:12]
        subprocess.run([_bin("psql"), "-X", "-q", "-v", "ON_ERROR_STOP=1", "-d", server_url,
                        "-c", "CREATE DATABASE " + name], check=True, stdout=subprocess.DEVNULL)
        _made[key] = server_url.rsplit("/", 1)[0] + "/" + name
    return _made[key]


def main(argv):
    if "--" not in argv:
        sys.exit("usage: pg_cluster.py -- COMMAND [ARGS...]")
    command = argv[argv.index("--") + 1:]
    cluster = PgCluster()
    try:
        cluster.start()
        env = dict(os.environ, MIRSPLAN_TEST_DATABASE=cluster.url())
        started = time.monotonic()
        rc = subprocess.call(command, env=env)
        print("pg_cluster: %s exited %d after %.1f s" % (command[0], rc, time.monotonic() - started),
              file=sys.stderr)
        if rc != 0:
            print("pg_cluster: postgres.log tail:\n" + cluster.log_tail(), file=sys.stderr)
        return rc
    finally:
        cluster.remove()


if __name__ == "__main__":
    sys.exit(main(sys.argv))
