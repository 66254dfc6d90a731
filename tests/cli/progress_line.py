#!/usr/bin/env python3
"""The CLI's progress line: `platefit convert` of a CT volume with stderr on a
pseudo-terminal shows "reading N%" and "isosurface N%", rewritten in place
(carriage returns) and erased at the end; with stderr in a pipe, or with
--quiet, none of it. usage: progress_line.py PLATEFIT"""
import os
import pty
import re
import subprocess
import sys
import tempfile

platefit = sys.argv[1]


def run_on_pty(arguments):
    """stderr of the program on a pty (stdout in a pipe); returns (code, stderr bytes)."""
    master, slave = pty.openpty()
    process = subprocess.Popen([platefit] + arguments, stdout=subprocess.PIPE, stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the program closed its end
            break
        if not chunk:
            break
        chunks.append(chunk)
    process.stdout.read()
    code = process.wait()
    os.close(master)
    return code, b"".join(chunks)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


with tempfile.TemporaryDirectory() as folder:
    volume = os.path.join(folder, "head.nrrd")
    subprocess.run([platefit, "bench-volume", "--size", "160,160,96", "--runs", "1", "--keep-volume", volume],
                   check=True, stdout=subprocess.DEVNULL)
    convert = ["convert", volume, "--iso", "bone", "-o", os.path.join(folder, "head.stl")]

    code, shown = run_on_pty(convert)
    text = shown.decode("utf-8", "replace")
    if code != 0:
        fail("convert on a pty exited with %d: %s" % (code, text))
    isosurface = [int(p) for p in re.findall(r"\risosurface (\d+)%\x1b\[K", text)]
    reading = [int(p) for p in re.findall(r"\rreading (\d+)%\x1b\[K", text)]
    if len(isosurface) < 10:
        fail("on a pty, expected the isosurface's line rewritten in place many times, got %r" % text)
    if isosurface != sorted(isosurface) or isosurface[-1] < 50:
        fail("the isosurface's percentages should grow: %r" % isosurface)
    if not reading:
        fail("on a pty, expected a 'reading N%%' line, got %r" % text)
    if not text.count("\r\x1b[K"):
        fail("the line is never erased: %r" % text)
    # Whatever convert prints after the work starts on a line of its own.
    for line in text.replace("\r\n", "\n").split("\n"):
        visible = line.split("\r")[-1]
        if re.search(r"\d+%", visible) and "\x1b[K" not in line:
            fail("a progress percentage left in the output: %r" % line)

    piped = subprocess.run([platefit] + convert, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if piped.returncode != 0:
        fail("convert in a pipe exited with %d" % piped.returncode)
    if b"\r" in piped.stderr or re.search(rb"isosurface \d+%", piped.stderr):
        fail("in a pipe there must be no progress line: %r" % piped.stderr)

    code, quiet = run_on_pty(convert + ["--quiet"])
    if code != 0:
        fail("convert --quiet exited with %d" % code)
    if b"%" in quiet or b"\x1b[K" in quiet:
        fail("with --quiet there must be no progress line: %r" % quiet)

print("progress line: %d isosurface updates on a pty, none in a pipe or with --quiet" % len(isosurface))
