"""The code blocks of README.md, for the tests that run its commands and recipes as printed.

A block is a fenced one (``` or ```sh, ```python, ...) together with the heading of the section
it is in, so that a test can name the block it runs and fails when the README loses it."""

import os
import re

README = os.path.join(os.path.dirname(__file__), "..", "..", "README.md")


def blocks(path=README):
    """[(heading, language, text)] of every fenced block, in order. A block indented under a list
    item (its fence indented) is given without that indentation."""
    found, heading, language, lines, indent = [], "", None, None, ""
    with open(path, encoding="utf-8") as readme:
        for line in readme:
            fence = re.match(r"^( *)```(\w*)\s*$", line)
            if lines is None and fence:
                indent, language, lines = fence.group(1), fence.group(2), []
            elif lines is not None and line.lstrip(" ").startswith("```"):
                found.append((heading, language, "".join(lines)))
                lines = None
            elif lines is not None:
                lines.append(line[len(indent):] if line.startswith(indent) else line.lstrip(" "))
            elif line.startswith("#"):
                heading = line.lstrip("#").strip()
    return found


def block(heading, language, containing="", path=README):
    """The one block of `language` under `heading` that contains `containing`; an AssertionError
    naming what is missing when there is none or more than one."""
    chosen = [text for h, l, text in blocks(path) if h == heading and l == language and containing in text]
    assert len(chosen) == 1, "README.md: %d %s blocks under '%s' contain %r" % (len(chosen), language, heading, containing)
    return chosen[0]


def inline_code(path=README):
    """[(heading, text)] of every inline code span outside the fenced blocks, in order. A span may
    wrap over the lines of its paragraph; its line breaks and runs of spaces read as one space."""
    found, heading, paragraph, fenced = [], "", [], False

    def flush():
        text = " ".join(paragraph)
        found.extend((heading, " ".join(span.split())) for span in re.findall(r"`([^`]+)`", text))
        paragraph.clear()

    with open(path, encoding="utf-8") as readme:
        for line in readme:
            if re.match(r"^ *```", line):
                flush()
                fenced = not fenced
            elif fenced:
                continue
            elif line.startswith("#"):
                flush()
                heading = line.lstrip("#").strip()
            elif not line.strip():
                flush()
            else:
                paragraph.append(line.strip())
    flush()
    return found


def commands(text):
    """The shell commands of a block, in order, each as printed: a line continued with a trailing
    backslash joins the next, a here-document (<<'EOF' ... EOF) stays with its command; blank
    lines and comment lines are left out."""
    found, current, terminator = [], [], None
    for line in text.splitlines():
        if terminator is not None:
            current.append(line)
            if line.strip() == terminator:
                found.append("\n".join(current))
                current, terminator = [], None
            continue
        if not current and (not line.strip() or line.lstrip().startswith("#")):
            continue
        current.append(line)
        heredoc = re.search(r"<<-?\s*(['\"]?)(\w+)\1", line)
        if heredoc:
            terminator = heredoc.group(2)
        elif not line.endswith("\\"):
            found.append("\n".join(current))
            current = []
    assert not current, "unterminated command in a README block: %r" % "\n".join(current)
    return found
