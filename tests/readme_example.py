#!/usr/bin/env python3
# Copyright (c) 2026 the skelhex authors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks that the C++ example of the README's Library section is the consumer project's source
(tests/consumer/main.cpp), which install.find_package_consumer builds against the installed
library: the README's example then compiles as written.

Usage: readme_example.py README.md tests/consumer/main.cpp
"""
import difflib
import re
import sys


def library_example(readme):
    section = readme.split("\n## Library\n", 1)
    if len(section) != 2:
        raise SystemExit("README.md has no '## Library' section")
    block = re.search(r"```cpp\n(.*?)```", section[1].split("\n## ", 1)[0], re.S)
    if not block:
        raise SystemExit("the Library section of README.md has no ```cpp block")
    return block.group(1)


def main():
    readme_path, source_path = sys.argv[1:3]
    with open(readme_path, encoding="utf-8") as f:
        example = library_example(f.read())
    with open(source_path, encoding="utf-8") as f:
        source = f.read()
    if example == source:
        print("the README's library example is", source_path)
        return 0
    sys.stdout.writelines(difflib.unified_diff(source.splitlines(True), example.splitlines(True),
                                               source_path, "README.md (Library)"))
    return 1


if __name__ == "__main__":
    sys.exit(main())
