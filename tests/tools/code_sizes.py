#!/usr/bin/env python3
"""Lists production functions over 80 lines and files over 500 lines (the developers'
guide's limits) in app/, viewer/ and stream/. Usage: code_sizes.py [ROOT] [--all]
(--all: also print the ten longest functions). A function is a brace block whose
enclosing scopes are only namespaces, classes or extern blocks and whose head has a
parameter list; lambdas and control blocks inside it count toward it."""
import os
import re
import sys

FOLDERS = ("app", "viewer", "stream")
FUNCTION_LIMIT, FILE_LIMIT = 80, 500
SCOPE = re.compile(r"\b(namespace|class|struct|union|enum|extern)\b")
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else|try)\b")


def strip(text):
    """Source text with comments, strings and char literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i)); i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end])); i = end
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i)); i = j + 1
        else:
            out.append(c); i += 1
    # Preprocessor lines (#if __has_include(...)) are not function heads.
    return re.sub(r"(?m)^[ \t]*#.*$", lambda m: " " * len(m.group(0)), "".join(out))


def functions(path):
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    stack, head_start, found = [], 0, []
    for i, c in enumerate(text):
        if c == "{":
            head = text[head_start:i]
            in_function = any(kind == "function" for kind, _, _ in stack)
            if in_function:
                kind = "block"
            elif SCOPE.search(head) and "(" not in head.split("=")[0]:
                kind = "scope"
            elif "(" in head and not CONTROL.match(head.strip()):
                kind = "function"
            else:
                kind = "block"
            name = head.strip().split("(")[0].split()[-1] if kind == "function" and head.strip().split("(")[0].split() else ""
            stack.append((kind, text.count("\n", 0, i) + 1, name))
            head_start = i + 1
        elif c == "}":
            if stack:
                kind, line, name = stack.pop()
                if kind == "function":
                    end = text.count("\n", 0, i) + 1
                    found.append((end - line + 1, name, line))
            head_start = i + 1
        elif c == ";":
            head_start = i + 1
    return found


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    root = args[0] if args else "."
    show_all = "--all" in sys.argv
    big_files, long_functions, everything = [], [], []
    for folder in FOLDERS:
        for dirpath, _, files in os.walk(os.path.join(root, folder)):
            for f in sorted(files):
                if not f.endswith((".cpp", ".h")):
                    continue
                path = os.path.join(dirpath, f)
                rel = os.path.relpath(path, root)
                lines = sum(1 for _ in open(path, encoding="utf-8", errors="replace"))
                if lines > FILE_LIMIT:
                    big_files.append((lines, rel))
                for length, name, line in functions(path):
                    everything.append((length, f"{rel}:{line} {name}"))
                    if length > FUNCTION_LIMIT:
                        long_functions.append((length, f"{rel}:{line} {name}"))
    print(f"files over {FILE_LIMIT} lines: {len(big_files)}")
    for lines, rel in sorted(big_files, reverse=True):
        print(f"  {lines:5d}  {rel}")
    print(f"functions over {FUNCTION_LIMIT} lines: {len(long_functions)}")
    for length, where in sorted(long_functions, reverse=True):
        print(f"  {length:5d}  {where}")
    if show_all:
        print("longest functions:")
        for length, where in sorted(everything, reverse=True)[:10]:
            print(f"  {length:5d}  {where}")


if __name__ == "__main__":
    main()
