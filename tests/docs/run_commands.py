#!/usr/bin/python3
"""run_commands.py [--write] SHIMMY DOC.md...: run the commands a documentation
page shows and check that their output is what the page says (--write: put the
programs' output into the page instead, for a person to review with git diff).

A page's blocks, in order, in one scratch folder (the examples folder copied in):
  ```ini file=NAME  (any language, with file=NAME): written to the file NAME.
  ```console        lines "$ COMMAND" (run by bash, `shimmy` on the PATH), each
                    followed by the output the page shows: standard output and
                    standard error as one stream.
Expected output is compared line by line, exactly, except that
  - lines starting with '#' (CSV provenance) are left out on both sides;
  - a line "..." stands for any number of lines (up to the next shown line);
  - trailing spaces do not count.
Exit status 1 with a unified diff on the first command that differs."""
import difflib
import functools
import os
import re
import shutil
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```(\S*)(.*)$")


def blocks(path):
    """(kind, info, lines) of each fenced block."""
    out, cur = [], None
    for line in open(path, encoding="utf-8").read().splitlines():
        m = FENCE.match(line)
        if cur is None and m and m.group(1):
            cur = (m.group(1), m.group(2).strip(), [])
        elif cur is not None and line.startswith("```"):
            out.append(cur)
            cur = None
        elif cur is not None:
            cur[2].append(line)
    return out


def commands(lines):
    """(command, expected lines) pairs of a console block."""
    out = []
    for line in lines:
        if line.startswith("$ "):
            out.append((line[2:], []))
        elif out:
            out[-1][1].append(line)
    return out


def matches(expected, actual):
    """Does actual fit expected, '...' lines matching any run of lines?"""
    @functools.lru_cache(maxsize=None)
    def fit(i, j):
        if i == len(expected):
            return j == len(actual)
        if expected[i] == "...":
            return any(fit(i + 1, k) for k in range(j, len(actual) + 1))
        return j < len(actual) and expected[i] == actual[j] and fit(i + 1, j + 1)
    return fit(0, 0)


def clean(lines):
    return [l.rstrip() for l in lines if not l.startswith("#")]


def rewrite(doc, outputs):
    """The page with each console command followed by its output."""
    out, in_console, skipping = [], False, False
    for line in open(doc, encoding="utf-8").read().splitlines():
        m = FENCE.match(line)
        if not in_console and m and m.group(1) == "console":
            in_console = True
        elif in_console and line.startswith("```"):
            in_console = skipping = False
        elif in_console and line.startswith("$ "):
            out.append(line)
            out.extend(outputs.get(line[2:], []))
            skipping = True
            continue
        elif in_console and skipping:
            continue
        out.append(line)
    with open(doc, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


def main():
    args = sys.argv[1:]
    write = args[:1] == ["--write"]
    if write:
        args = args[1:]
    shimmy = os.path.abspath(args[0])
    top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env = dict(os.environ, PATH=os.path.dirname(shimmy) + os.pathsep + os.environ["PATH"],
               OMP_NUM_THREADS="2", LC_ALL="C")
    failed = 0
    for doc in args[1:]:
        outputs = {}
        with tempfile.TemporaryDirectory() as work:
            shutil.copytree(os.path.join(top, "examples"), os.path.join(work, "examples"))
            n = 0
            for kind, info, lines in blocks(doc):
                m = re.search(r"\bfile=(\S+)", info)
                if m:
                    with open(os.path.join(work, m.group(1)), "w", encoding="utf-8") as f:
                        f.write("\n".join(lines) + "\n")
                    continue
                if kind != "console":
                    continue
                for cmd, expected in commands(lines):
                    n += 1
                    r = subprocess.run(["bash", "-c", cmd], cwd=work, env=env,
                                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                       text=True, timeout=300)
                    actual = clean(r.stdout.splitlines())
                    want = clean(expected)
                    outputs[cmd] = actual
                    if not write and not matches(want, actual):
                        failed += 1
                        print(f"{doc}: '$ {cmd}' does not print what the page shows:")
                        sys.stdout.writelines(difflib.unified_diff(
                            [l + "\n" for l in want], [l + "\n" for l in actual],
                            "the page", "the program"))
            print(f"{doc}: {n} commands run")
        if write:
            rewrite(doc, outputs)
    if failed:
        print("If the programs' output is the right one (a deliberate change), put it into the "
              "page with\n  tests/docs/run_commands.py --write SHIMMY PAGE\nand review the "
              "page's git diff.")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
