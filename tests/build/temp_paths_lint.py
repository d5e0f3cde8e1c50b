#!/usr/bin/env python3
"""Fails when a test, or a script a test runs, names a fixed path under the temporary folder.

ctest runs test cases as processes side by side, and two test runs may share a machine, so
a fixed name there is a race. What is allowed instead:
  C++      mmc::testing::TestDir (tests/support/test_dir.h, the one file that may call
           testing::TempDir());
  Python   pytest's tmp_path, tempfile.mkdtemp() / TemporaryDirectory();
  shell    mktemp -d (with or without a /tmp/NAME.XXXXXX template).

usage: temp_paths_lint.py ROOT                  checks the repository at ROOT
       temp_paths_lint.py --text NAME TEXT      checks TEXT as if it were the file NAME
Prints each offending line as FILE:LINE: TEXT and exits 1 if there is any, 0 otherwise.
"""
import pathlib
import re
import sys

ALLOWED = {"tests/support/test_dir.h", "tests/build/temp_paths_lint.py"}  # the helper, and this
CPP = re.compile(r"TempDir\s*\(|\"/tmp\b|getenv\(\s*\"(TEST_)?TMPDIR\"")
PYTHON = re.compile(r"gettempdir\s*\(|[\"']/tmp\b|environ(\.get)?[\[(]\s*[\"']TMPDIR")
SHELL_PATH = re.compile(r"/tmp\b|\$\{?TMPDIR\b")
SHELL_MKTEMP = re.compile(r"mktemp\b[^)]*")
COMMENT = {".cc": re.compile(r"//.*"), ".h": re.compile(r"//.*"), ".py": re.compile(r"(^|\s)#.*"),
           ".sh": re.compile(r"(^|\s)#.*")}


def offending(name, text):
    """Lines of the file `name` (its text) that name a fixed temporary path."""
    suffix = pathlib.PurePath(name).suffix
    for number, line in enumerate(text.splitlines(), 1):
        code = COMMENT[suffix].sub("", line) if suffix in COMMENT else line
        if suffix in (".cc", ".h"):
            bad = CPP.search(code)
        elif suffix == ".py":
            bad = PYTHON.search(code)
        elif suffix == ".sh":
            bad = SHELL_PATH.search(SHELL_MKTEMP.sub("", code))
        else:
            bad = None
        if bad:
            yield number, line.strip()


def files(root):
    """The tests' sources and the scripts and examples that tests run, relative to root."""
    for pattern in ("tests/**/*.cc", "tests/**/*.h", "tests/**/*.py", "tests/**/*.sh",
                    "scripts/*.sh", "scripts/*.py", "examples/**/*.py"):
        for path in sorted(root.glob(pattern)):
            rel = path.relative_to(root).as_posix()
            if rel not in ALLOWED:
                yield rel, path.read_text(errors="replace")


def main(argv):
    if len(argv) == 4 and argv[1] == "--text":
        checked = [(argv[2], argv[3])]
    elif len(argv) == 2:
        checked = list(files(pathlib.Path(argv[1])))
    else:
        print(__doc__, file=sys.stderr)
        return 2
    found = 0
    for name, text in checked:
        for number, line in offending(name, text):
            print(f"{name}:{number}: a fixed path under the temporary folder: {line}")
            found += 1
    if found:
        print(f"{found} line(s) name a fixed temporary path; use TestDir, tmp_path or mktemp -d",
              file=sys.stderr)
        return 1
    print(f"{len(checked)} files: no fixed temporary path")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
