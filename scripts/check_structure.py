#!/usr/bin/env python3
"""Structure limits of the code (issue 13): no function longer than MAX_FUNCTION lines and no
file longer than MAX_FILE lines under solver/ and verification/. A function is a brace block
opened at namespace or class scope after a ')' (or a ')' followed by qualifiers); lambdas and
blocks inside it count towards it. Prints every offender; exit 1 when there is any."""
import re
import sys
from pathlib import Path

MAX_FUNCTION = 100
MAX_FILE = 500


def strip(text):
    """Blanks out comments, string and character literals, keeping line breaks."""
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
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i)); i = j + 1
        else:
            out.append(c); i += 1
    return "".join(out)


def functions(path):
    text = strip(path.read_text())
    depth_kinds = []  # 'scope' (namespace/class/extern) or 'func' or 'block'
    results = []
    start_line = None
    line = 1
    last_code = ""
    for idx, c in enumerate(text):
        if c == "\n":
            line += 1
        if c == "{":
            head = text[max(0, idx - 400):idx]
            head_stripped = head.rstrip()
            inside_func = "func" in depth_kinds
            if inside_func:
                depth_kinds.append("block")
            elif re.search(r"\b(namespace|class|struct|union|enum)\b[^;{}()]*$", head) or \
                    re.search(r'extern\s*$', head):
                depth_kinds.append("scope")
            elif re.search(r"\)\s*(const|override|final|noexcept|mutable|->\s*[\w:<>,\s*&]+|\s)*$", head_stripped) \
                    or re.search(r"\)\s*:\s*[\s\S]*\)\s*$", head_stripped):
                depth_kinds.append("func")
                start_line = line
                m = re.search(r"([~\w:]+)\s*\([^()]*(\([^()]*\)[^()]*)*\)[^()]*$", head_stripped)
                name = m.group(1) if m else "?"
                results.append([name, start_line, None])
            else:
                depth_kinds.append("block")
        elif c == "}":
            if depth_kinds:
                kind = depth_kinds.pop()
                if kind == "func" and "func" not in depth_kinds:
                    results[-1][2] = line
    return [(n, s, e - s + 1) for n, s, e in results if e is not None]


def self_test():
    """The scanner must see a function one line over the limit, and not one at it: otherwise the
    check could not fail."""
    import tempfile
    body = "  int x = 0;\n"
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / "probe.cpp"
        f.write_text("namespace a {\nint at_limit(int y) {\n" + body * (MAX_FUNCTION - 2) + "}\n"
                     "struct S {\n  void over(int y) const {\n" + body * (MAX_FUNCTION - 1) + "  }\n};\n}\n")
        found = {name: length for name, _, length in functions(f)}
    return found.get("at_limit") == MAX_FUNCTION and found.get("over") == MAX_FUNCTION + 1


def main():
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent
    if not self_test():
        print("structure: the scanner does not measure a probe function right")
        return 2
    bad = []
    scanned = 0
    for top in ("solver", "verification"):
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in (".cpp", ".hpp"):
                continue
            scanned += 1
            rel = path.relative_to(root)
            lines = path.read_text().count("\n")
            if lines > MAX_FILE:
                bad.append(f"{rel}: {lines} lines (limit {MAX_FILE})")
            for name, start, length in functions(path):
                if length > MAX_FUNCTION:
                    bad.append(f"{rel}:{start}: {name} is {length} lines (limit {MAX_FUNCTION})")
    if scanned == 0:
        print(f"structure: no source file under {root}/solver or {root}/verification")
        return 2
    for b in bad:
        print(b)
    print(f"structure: {scanned} files, {len(bad)} over the limits")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
