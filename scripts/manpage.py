#!/usr/bin/env python3
"""manpage.py: write shimmy's manual page (roff, section 1) from its help texts.

    python3 scripts/manpage.py path/to/shimmy shimmy.1

The page is made of `shimmy --help` (the list of commands), `shimmy --version`
and `shimmy COMMAND --help` for each command: so it says what the program says
and cannot drift from it. The options that every command shares are given once,
in OPTIONS; each command's own options under COMMANDS.
"""
import re
import subprocess
import sys


def run(binary, *args):
    return subprocess.run([binary, *args], check=True, capture_output=True,
                          text=True).stdout


def roff_text(line):
    """Escape a line of help text for roff: backslashes, leading dots and quotes, dashes."""
    line = line.replace("\\", "\\e").replace("-", "\\-")
    if line.startswith((".", "'")):
        line = "\\&" + line
    return line


# An option line: two spaces, the option and its argument, two or more spaces, the text.
# An option whose argument fills the column is followed by a single space.
OPTION = re.compile(r"^  (--\S+(?: [^ ].*?)?)(?:\s{2,}| (?=[a-z(]))(.*)$")


def blocks(text):
    """Split a help text into (heading, lines) blocks at lines ending in ':' at column 0."""
    heading, lines, out = None, [], []
    for line in text.rstrip("\n").split("\n"):
        if re.match(r"^[a-z][a-z ]*:$", line):
            out.append((heading, lines))
            heading, lines = line[:-1], []
        else:
            lines.append(line)
    out.append((heading, lines))
    return out


def emit_options(lines, out):
    for line in lines:
        if not line.strip():
            continue
        m = OPTION.match(line)
        if m:
            opt, _, arg = m.group(1).partition(" ")
            out.append(".TP")
            out.append("\\fB%s\\fR%s" % (roff_text(opt), (" \\fI%s\\fR" % roff_text(arg)) if arg else ""))
            out.append(roff_text(m.group(2)))
        else:  # a continuation of the option before
            out.append(roff_text(line.strip()))


def emit_prose(lines, out):
    """Paragraphs; indented lines (examples, lists) are kept as they are, unfilled."""
    verbatim = False
    for line in lines:
        if not line.strip():
            if verbatim:
                out.append(".RE")
                out.append(".fi")
                verbatim = False
            out.append(".PP")
        elif line.startswith("  "):
            if not verbatim:
                out.append(".nf")
                out.append(".RS 4")
                verbatim = True
            out.append(roff_text(line[2:]))
        else:
            if verbatim:
                out.append(".RE")
                out.append(".fi")
                verbatim = False
            out.append(roff_text(line))
    if verbatim:
        out.append(".RE")
        out.append(".fi")


def main():
    binary, path = sys.argv[1], sys.argv[2]
    top = run(binary, "--help")
    version = run(binary, "--version").split()[-1]
    summary = top.split("\n")[2].strip().rstrip(".")
    commands = []
    for heading, lines in blocks(top):
        if heading == "commands":
            commands = [(l.split()[0], l.split(None, 1)[1]) for l in lines if l.startswith("  ")]

    out = ['.TH SHIMMY 1 "" "shimmy %s" "User Commands"' % version,
           ".SH NAME", "shimmy \\- " + roff_text(summary[0].lower() + summary[1:]),
           ".SH SYNOPSIS", "\\fBshimmy\\fR \\fICOMMAND\\fR [\\fIOPTIONS\\fR]",
           ".br", "\\fBshimmy\\fR \\fICOMMAND\\fR \\-\\-help",
           ".br", "\\fBshimmy\\fR \\-\\-version",
           ".SH DESCRIPTION", roff_text(summary) + ".",
           "The commands:"]
    for name, what in commands:
        out += [".TP", "\\fB%s\\fR" % name, roff_text(what)]

    common, footer, sections = None, None, []
    for name, _ in commands:
        text = run(binary, name, "--help")
        parts = blocks(text)
        usage = parts[0][1]
        sections.append(".SS " + name)
        sections.append(".nf")
        sections.append("\\fB" + roff_text(usage[0].replace("usage: ", "")) + "\\fR")
        sections.append(".fi")
        emit_prose(usage[1:], sections)
        for heading, lines in parts[1:]:
            if heading == "common options":
                # the shared options, then (after a blank line) the shared closing note
                if "" in lines:
                    cut = lines.index("")
                    lines, tail = lines[:cut], lines[cut + 1:]
                    footer = footer or tail
                common = common or lines
                continue
            sections.append(".PP")
            sections.append("\\fI%s:\\fR" % roff_text(heading))
            sections.append(".RS 4")
            if heading.endswith("options"):
                emit_options(lines, sections)
            else:
                emit_prose(lines, sections)
            sections.append(".RE")

    out.append(".SH OPTIONS")
    out.append("Options every command takes:")
    emit_options(common or [], out)
    if footer:
        out.append(".PP")
        emit_prose(footer, out)
    out.append(".SH COMMANDS")
    out += sections
    out += [".SH EXIT STATUS", "0 success, 1 the computation failed, 2 bad input.",
            ".SH SEE ALSO", "The README and docs/ of the shimmy sources; the library's headers "
            "under include/shimmy/, starting from shimmy/shimmy.h."]
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
