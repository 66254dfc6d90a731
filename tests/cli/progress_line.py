#!/usr/bin/env python3
"""The CLI's progress line: on a pseudo-terminal, `platefit convert` of a CT
volume shows "reading N%" and "isosurface N%", `platefit export` of a plan of
many plates "plates N%" and `platefit report` "pictures N%" (when it can draw
them), each rewritten in place (carriage returns) and erased at the end; with
stderr in a pipe, or with --quiet, none of it. usage: progress_line.py PLATEFIT"""
import json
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


def percentages(text, stage):
    """The percentages of stage's line, each written over the line before it."""
    return [int(p) for p in re.findall(r"\r" + stage + r" (\d+)%\x1b\[K", text)]


def check_shown(command, text, stage, updates):
    """stage's line rewritten at least `updates` times with growing percentages,
    and erased, with no percentage left in what stays on the screen."""
    shown = percentages(text, stage)
    if len(shown) < updates:
        fail("%s on a pty: expected the '%s N%%' line rewritten in place at least %d times, got %r"
             % (command, stage, updates, text))
    if shown != sorted(shown):
        fail("%s: the %s percentages should grow: %r" % (command, stage, shown))
    if not text.count("\r\x1b[K"):
        fail("%s: the line is never erased: %r" % (command, text))
    # Whatever the command prints after the work starts on a line of its own.
    for line in text.replace("\r\n", "\n").split("\n"):
        visible = line.split("\r")[-1]
        if re.search(r"\d+%", visible) and "\x1b[K" not in line:
            fail("%s: a progress percentage left in the output: %r" % (command, line))
    return shown


def check_absent(arguments, stage):
    """No progress in a pipe, nor on a pty with --quiet; returns stdout of the piped run."""
    piped = subprocess.run([platefit] + arguments, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if piped.returncode != 0:
        fail("%s in a pipe exited with %d" % (arguments[0], piped.returncode))
    if b"\r" in piped.stderr or re.search(rb"%s \d+%%" % stage.encode(), piped.stderr):
        fail("%s in a pipe: there must be no progress line: %r" % (arguments[0], piped.stderr))
    code, quiet = run_on_pty(arguments + ["--quiet"])
    if code != 0:
        fail("%s --quiet exited with %d" % (arguments[0], code))
    if b"%" in quiet or b"\x1b[K" in quiet:
        fail("%s --quiet: there must be no progress line: %r" % (arguments[0], quiet))
    return piped.stdout


def run_shown(arguments):
    code, shown = run_on_pty(arguments)
    text = shown.decode("utf-8", "replace")
    if code != 0:
        fail("%s on a pty exited with %d: %s" % (arguments[0], code, text))
    return text


def plan_of_many(folder, surface, count):
    """A plan of `count` copies of one plate placed on surface (the bench's way of
    making a long plan)."""
    one = os.path.join(folder, "one.json")
    # A point on the synthetic head's front (its least y), the plate snapped to it.
    subprocess.run([platefit, "place", "--mesh", surface, "--plate", "M-4138", "--center", "39,5,37",
                    "--save-plan", one], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(one) as file:
        plan = json.load(file)
    plan["plates"] = plan["plates"] * count
    many = os.path.join(folder, "plan_%d.json" % count)
    with open(many, "w") as file:
        json.dump(plan, file)
    return many


with tempfile.TemporaryDirectory() as folder:
    volume = os.path.join(folder, "head.nrrd")
    subprocess.run([platefit, "bench-volume", "--size", "160,160,96", "--runs", "1", "--keep-volume", volume],
                   check=True, stdout=subprocess.DEVNULL)
    surface = os.path.join(folder, "head.stl")
    convert = ["convert", volume, "--iso", "bone", "-o", surface]
    text = run_shown(convert)
    isosurface = check_shown("convert", text, "isosurface", 10)
    if isosurface[-1] < 50:
        fail("the isosurface's percentages should reach past half: %r" % isosurface)
    check_shown("convert", text, "reading", 1)
    check_absent(convert, "isosurface")

    plates = 200
    export = ["export", "--plan", plan_of_many(folder, surface, plates), "--out",
              os.path.join(folder, "plates.stl")]
    text = run_shown(export)
    exported = check_shown("export", text, "plates", 20)
    said = check_absent(export, "plates")
    if b"(%d plates, " % plates not in said:
        fail("export should write all %d plates: %r" % (plates, said))

    report = ["report", "--plan", plan_of_many(folder, surface, 5), "--out", os.path.join(folder, "R.md")]
    text = run_shown(report)
    if "no pictures" in text:
        print("report: no pictures can be drawn here (%s), its progress left unchecked"
              % text.split("no pictures", 1)[1].splitlines()[0])
        pictures = []
    else:
        pictures = check_shown("report", text, "pictures", 4)
        check_absent(report, "pictures")

print("progress line: %d isosurface, %d plates and %d pictures updates on a pty, none in a pipe or with --quiet"
      % (len(isosurface), len(exported), len(pictures)))
