#!/usr/bin/env python3
"""Layout report: how far each header reaches, and where code has grown.

  python3 scripts/layout_report.py [--functions N] [--lines N] [--methods N]

Prints, for the library under source/ and include/suture/:
  * for each project header, how many translation units under source/
    include it (directly or through other project headers): the number
    that recompile when the header changes;
  * files longer than --lines (default 800);
  * function bodies longer than --functions lines (default 80);
  * classes declaring more than --methods member functions (default 25).
It reads the sources only (no compiler): brace matching that skips
comments, strings and character literals.
"""
import argparse
import os
import re
import sys

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
include_root = os.path.join(top, "include")
source_root = os.path.join(top, "source")
include_re = re.compile(r'^\s*#\s*include\s*<(suture/[^>]+)>', re.M)


def files_under(root, suffix):
    out = []
    for folder, _, names in os.walk(root):
        out += [os.path.join(folder, n) for n in names if n.endswith(suffix)]
    return sorted(out)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def strip(text):
    """Comments, strings and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def direct_includes(path):
    return include_re.findall(read(path))


def reach():
    headers = {os.path.relpath(h, include_root): h
               for h in files_under(os.path.join(include_root, "suture"), ".h")}
    closure = {}

    def close(name, seen):
        if name in closure:
            return closure[name]
        result = set()
        for inc in direct_includes(headers[name]) if name in headers else []:
            if inc not in seen:
                result |= {inc} | close(inc, seen | {inc})
        closure[name] = result
        return result

    units = files_under(source_root, ".cc")
    count = {h: 0 for h in headers}
    for unit in units:
        seen = set()
        for inc in direct_includes(unit):
            seen |= {inc} | close(inc, {inc})
        for h in seen:
            if h in count:
                count[h] += 1
    return len(units), count


def functions(text):
    """(name, first line, length in lines) of each function body."""
    s = strip(text)
    found, stack, start = [], [], 0
    for m in re.finditer(r"[{};]", s):
        ch = m.group()
        if ch == "{":
            head = s[start:m.start()]
            # template parameter lists may say `class`; a lambda in a
            # default argument is not a body
            bare = re.sub(r"template\s*<[^{;]*?>\s*(?=\w)", " ", head)
            is_function = (")" in bare and not re.search(
                r"\b(namespace|class|struct|enum|union)\b", bare)
                and not re.search(r"(=|\[[^\]]*\]\s*\([^()]*\))\s*$",
                                  bare.strip())
                and not re.match(r"\s*(if|for|while|switch|catch|do)\b",
                                 bare.strip().split("\n")[-1])
                and not any(k for k in stack if k[0] == "function"))
            line = s.count("\n", 0, m.start()) + 1
            name = ""
            if is_function:
                mm = re.search(r"((?:\w+(?:<[^<>()]*>)?::)*~?\w+)\s*\(", bare)
                name = mm.group(1) if mm else bare.strip().split("\n")[-1]
            stack.append(("function" if is_function else "block", line, name))
            start = m.end()
        elif ch == "}":
            if stack:
                kind, line, name = stack.pop()
                if kind == "function":
                    end = s.count("\n", 0, m.start()) + 1
                    found.append((name, line, end - line + 1))
            start = m.end()
        else:
            start = m.end()
    return found


def methods(text):
    """Member function declarations per class in a header."""
    s = strip(text)
    result = {}
    for m in re.finditer(r"\b(class|struct)\s+(\w+)\s*(final\s*)?(:[^{;]*)?\{", s):
        depth, i = 1, m.end()
        body_start = i
        while i < len(s) and depth:
            depth += {"{": 1, "}": -1}.get(s[i], 0)
            i += 1
        body = s[body_start:i - 1]
        # top level of the class body only
        flat, d = [], 0
        for c in body:
            if c == "{":
                d += 1
            if d == 0:
                flat.append(c)
            if c == "}":
                d -= 1
        flat = "".join(flat)
        decls = re.findall(r"(?:^|[;:}])\s*(?:template\s*<[^>]*>\s*)?"
                           r"(?:(?:static|virtual|inline|explicit|constexpr|"
                           r"friend)\s+)*[\w:<>,\s&*~]*?\b(~?\w+)\s*\([^;{]*\)"
                           r"\s*(?:const)?\s*(?:override|final|noexcept)?\s*"
                           r"(?:=\s*\w+\s*)?[;{]", flat)
        names = [d for d in decls if d not in ("if", "for", "while", "switch",
                                               "return", "sizeof")]
        result[m.group(2)] = len(names)
    return result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--functions", type=int, default=80)
    ap.add_argument("--lines", type=int, default=800)
    ap.add_argument("--methods", type=int, default=25)
    ap.add_argument("--reach", action="store_true",
                    help="print every header's reach, not only the top ones")
    args = ap.parse_args()

    units, count = reach()
    print(f"translation units under source/: {units}")
    print("header reach (translation units that recompile when it changes):")
    ranked = sorted(count.items(), key=lambda kv: (-kv[1], kv[0]))
    for name, n in ranked if args.reach else ranked[:15]:
        print(f"  {n:3d}  {name}")

    sources = files_under(source_root, ".cc") + files_under(
        os.path.join(include_root, "suture"), ".h")
    lines = [(sum(1 for _ in open(p, encoding="utf-8")), p) for p in sources]
    print(f"files over {args.lines} lines:")
    for n, p in sorted(lines, reverse=True):
        if n > args.lines:
            print(f"  {n:5d}  {os.path.relpath(p, top)}")
    print(f"functions over {args.functions} lines:")
    for p in sources:
        for name, line, length in functions(read(p)):
            if length > args.functions:
                print(f"  {length:4d}  {os.path.relpath(p, top)}:{line}  {name}")
    print(f"classes with more than {args.methods} member functions "
          "(the larger of the header's declarations and the distinct "
          "definitions under source/):")
    defined = {}
    for p in files_under(source_root, ".cc"):
        for cls, name in re.findall(r"\b([A-Z]\w*)(?:<[^<>();]*>)?::(~?\w+)\s*\(",
                                    strip(read(p))):
            if name[0].islower() or name.lstrip("~") == cls:
                defined.setdefault(cls, set()).add(name)
    counts = {}
    for p in files_under(os.path.join(include_root, "suture"), ".h"):
        for cls, n in methods(read(p)).items():
            counts[cls] = (max(n, len(defined.get(cls, ()))),
                           os.path.relpath(p, top))
    for cls, (n, where) in sorted(counts.items(), key=lambda kv: -kv[1][0]):
        if n > args.methods:
            print(f"  {n:4d}  {cls}  ({where})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
