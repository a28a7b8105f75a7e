"""User text is data in every file it reaches, never a command: one table of
hostile strings (the shell's and gnuplot's substitutions, quotes,
backslashes, Markdown, HTML and spreadsheet syntax, UTF-8) times every sink
that writes them (campaign.csv, runs.jsonl, report.md, its rerun commands,
report.html, the figures' SVG, effective.ini, summary.json, trace.csv),
through tfservo-campaign, --report-only, tfservo.run_campaign, tfservo-run
and tfservo-plot. Each cell reads back literally, or escaped by its format's
rule (docs/reliability.md, "User text in the files"), and the canary file
that a command in the text would create is never there. The campaign file
lies in a folder whose name holds a space, a newline, a byte that is not
UTF-8, a quote and $(...), a legal Linux name."""

import csv
import html.parser
import json
import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ElementTree

import pytest

import tfservo
from conftest import SOURCE_DIR, command, read_json, read_runs_jsonl

# Text that a shell, gnuplot, Markdown, HTML or a spreadsheet would read as
# something else; {canary} is a file each command would create. One grid
# value each (no space, nor what the INI reader refuses: ';', '#', "${");
# a "//" after a space starts a comment, so the one that begins so is first.
HOSTILE = [
    "//starts-like-a-comment\\",
    "`touch$IFS{canary}`",  # sh backquotes, and gnuplot's in "..."
    "$(touch$IFS{canary})",  # sh command substitution
    'system("touch$IFS{canary}")',  # gnuplot's system()
    "@GPVAL_PWD",  # a gnuplot macro of a defined variable
    "''it's'quoted'",  # gnuplot reads '' at a string's start as the empty string
    '"double"quotes"',
    "back\\slash\\",  # ends in a backslash: a line continuation
    "<b>&copy&lt</b><script>",  # character references without their ;
    "|pipe|cell|",
    "**bold**_em_[link](x)`code`~~struck~~",
    "=HYPERLINK(\"http://x\")",
    "é€😀",
    "%s%n\\n",
]
FIELD = "experiment.description="
FAST = ["features.source=projection", "output.images=none", "experiment.max_frames=3"]


def printable(data):
    """text.h's printable: control characters as \\n, \\r, \\t or \\xHH, bytes that are not UTF-8 as \\xHH."""
    out = ""
    for ch in data.decode("utf-8", "surrogateescape"):
        o = ord(ch)
        if 0xDC80 <= o <= 0xDCFF:
            out += "\\x%02X" % (o - 0xDC00)
        elif ch in "\n\r\t":
            out += {"\n": "\\n", "\r": "\\r", "\t": "\\t"}[ch]
        elif o < 0x20 or o == 0x7F:
            out += "\\x%02X" % o
        else:
            out += ch
    return out


def markdown_unescaped(text):
    """CommonMark's backslash escapes read: a backslash before ASCII punctuation is that character."""
    return re.sub(r"\\([!-/:-@\[-`{-~])", r"\1", text)


def markdown_cells(row):
    """A pipe table row's cells, split at the pipes that are not escaped, trimmed."""
    cells, cell, i = [], "", 1
    while i < len(row):
        if row[i] == "\\" and i + 1 < len(row):
            cell += row[i:i + 2]
            i += 2
            continue
        if row[i] == "|":
            cells.append(cell.strip())
            cell = ""
        else:
            cell += row[i]
        i += 1
    return cells


def code_span(line):
    """The text of a line that is one CommonMark code span."""
    m = re.fullmatch(r"\s*(`+)(.*?)(?<!`)\1", line)
    assert m, line
    text = m.group(2)
    if len(text) >= 2 and text[0] == " " and text[-1] == " " and text.strip():
        text = text[1:-1]
    return text


class TableCells(html.parser.HTMLParser):
    """The text of every th and td of a page, character references read."""

    def __init__(self):
        super().__init__()
        self.cells, self.open = [], None

    def handle_starttag(self, tag, attrs):
        if tag in ("th", "td"):
            self.open = ""

    def handle_endtag(self, tag):
        if tag in ("th", "td") and self.open is not None:
            self.cells.append(self.open)
            self.open = None

    def handle_data(self, data):
        if self.open is not None:
            self.open += data


def html_cells(path):
    parser = TableCells()
    with open(path, encoding="utf-8") as f:
        parser.feed(f.read())
    return parser.cells


def svg_texts(path):
    """The text of every <text> of an SVG, which must be well-formed XML."""
    root = ElementTree.parse(path).getroot()
    return ["".join(e.itertext()) for e in root.iter() if e.tag.split("}")[-1] == "text"]


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    root = tmp_path_factory.mktemp("user_text")
    canary = root / "canary"
    values = [v.format(canary=canary) for v in HOSTILE]
    folder = os.fsencode(root) + b"/a dir \xff\n$(touch canary)'q"
    os.mkdir(folder)
    shutil.copy(os.path.join(SOURCE_DIR, "ini", "paper", "table1_thresholds.ini"), folder + b"/base.ini")
    ini = folder + b"/campaign \xfe.ini"
    with open(ini, "w", encoding="utf-8") as f:
        f.write("[campaign]\nname = user_text\nexperiments = []\nset = [" + " ".join(FAST) +
                "]\nrun_outputs = summary\n\n"
                "[random.h]\nbase = base.ini\ncount = 1\nseed = 7\nexperiment.description = " + " ".join(values) +
                "\n\n[random.-dash]\nbase = base.ini\ncount = 1\nseed = 7\n")
    cli = root / "cli"
    drawn = subprocess.run([command("TFSERVO_CAMPAIGN"), ini, "--out", cli, "--quiet"], capture_output=True)
    assert drawn.returncode == 0, drawn.stderr
    assert not canary.exists()
    return {"root": root, "canary": canary, "values": values, "folder": folder, "ini": ini, "cli": cli}


def label(value):
    return "random.h " + FIELD + value


@pytest.mark.parametrize("k", range(len(HOSTILE)))
def test_campaign_csv_and_runs_jsonl_hold_the_label(campaign, k):
    value = campaign["values"][k]
    with open(campaign["cli"] / "campaign.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    assert all(len(r) == len(rows[0]) for r in rows)
    groups = {r[1]: r for r in rows[1:]}
    assert label(value) in groups, sorted(groups)
    assert (FIELD + value) in groups[label(value)][2].split(" ")
    lines = read_runs_jsonl(campaign["cli"] / "runs.jsonl")
    line = next(line for line in lines if line["group"] == label(value))
    assert FIELD + value in line["overrides"]


def test_campaign_csv_text_cells_are_no_formulas(campaign):
    # A cell a spreadsheet would evaluate (= + - @ first) begins with a '.
    with open(campaign["cli"] / "campaign.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    names = {line["name"] for line in read_runs_jsonl(campaign["cli"] / "runs.jsonl")}
    dashed = [r for r in rows if r["group"] == "random.-dash"]
    assert [r["name"] for r in dashed] == ["'" + n for n in sorted(names) if n.startswith("-")] == ["'-dash-001"]
    assert all(r["frames"] == "3" and float(r["min_limit_margin"]) >= 0 for r in rows)


@pytest.mark.parametrize("k", range(len(HOSTILE)))
def test_report_md_shows_the_label_in_its_tables(campaign, k):
    value = campaign["values"][k]
    with open(campaign["cli"] / "report.md", encoding="utf-8") as f:
        md = f.read()
    table = md.split("## Statistics per group")[1].split("\n\n")[2].splitlines()
    columns = len(markdown_cells(table[0]))
    rows = {markdown_unescaped(markdown_cells(r)[0]): markdown_cells(r) for r in table[2:]}
    assert label(value) in rows, sorted(rows)
    assert len(rows[label(value)]) == columns
    pairs = md.split("## Paired comparisons")[1].split("\n\n")[2].splitlines()
    assert any(label(value) in map(markdown_unescaped, markdown_cells(r)[:2]) for r in pairs[2:])
    assert all(len(markdown_cells(r)) == 5 for r in pairs)


@pytest.mark.parametrize("k", range(len(HOSTILE)))
def test_report_md_rerun_command_gives_bash_the_run_words(campaign, k):
    value = campaign["values"][k]
    with open(campaign["cli"] / "report.md", encoding="utf-8") as f:
        md = f.read()
    failures = md.split("## First failures")[1]
    section = next(s for s in failures.split("\n### ")[1:] if markdown_unescaped(s.split("\n")[0]) == label(value))
    command_line = code_span(section.split("\n")[3])
    # In the folder where the $(touch canary) of the folder's name would touch.
    words = subprocess.run(["bash", "-c", 'tfservo-run() { printf "%s\\0" "$@"; }; ' + command_line],
                           cwd=campaign["root"], capture_output=True, check=True).stdout.split(b"\0")[:-1]
    assert words[0] == campaign["folder"] + b"/base.ini"
    assert words[1:].count(b"--set") == (len(words) - 1) // 2
    assert (FIELD + value).encode() in words
    assert not campaign["canary"].exists()


@pytest.mark.parametrize("k", range(len(HOSTILE)))
def test_report_html_cells_hold_the_label(campaign, k):
    assert label(campaign["values"][k]) in html_cells(campaign["cli"] / "report.html")


def test_report_html_data_gives_a_path_that_is_not_utf8_its_shell_word(campaign):
    # The page builds its rerun commands from its data: a path that is not
    # UTF-8 holds its invalid bytes as \\xHH there, and comes with its shell
    # word.
    with open(campaign["cli"] / "report.html", encoding="utf-8") as f:
        page = f.read()
    data = json.loads(page.split('<script type="application/json" id="tfservo-data">')[1].split("</script>")[0])
    base = campaign["folder"] + b"/base.ini"
    shown = "".join("\\x%02X" % (ord(c) - 0xDC00) if 0xDC80 <= ord(c) <= 0xDCFF else c
                    for c in base.decode("utf-8", "surrogateescape"))
    k = data["strings"].index(shown)
    assert all(words[0] == k for words in data["command"])
    word = subprocess.run(["bash", "-c", 'printf "%s" ' + data["words"][str(k)]], cwd=campaign["root"],
                          capture_output=True, check=True).stdout
    assert word == base
    assert not campaign["canary"].exists()


def assert_figures_show(out, values):
    for figure in ("success_rate", "frames_ecdf", "limit_margin"):
        texts = svg_texts(out / "plots" / (figure + ".svg"))
        for value in values:
            assert any(t.endswith(FIELD + value) for t in texts), (figure, value, texts)


def test_campaign_figures_show_the_labels_literally(campaign):
    assert_figures_show(campaign["cli"], campaign["values"])
    with open(campaign["cli"] / "report.md", encoding="utf-8") as f:
        assert "No figures" not in f.read()


def test_report_only_draws_them_again_and_runs_nothing(campaign):
    shutil.rmtree(campaign["cli"] / "plots")
    r = subprocess.run([command("TFSERVO_CAMPAIGN"), "--report-only", campaign["cli"]], capture_output=True)
    assert r.returncode == 0, r.stderr
    assert not campaign["canary"].exists()
    assert_figures_show(campaign["cli"], campaign["values"])


def test_run_campaign_draws_them_and_runs_nothing(campaign):
    result = tfservo.run_campaign(campaign["ini"], out=campaign["root"] / "py")
    assert len(result.groups) == len(HOSTILE) + 1
    assert not campaign["canary"].exists()
    assert_figures_show(campaign["root"] / "py", campaign["values"])


def test_the_campaign_file_name_is_kept_byte_for_byte(campaign):
    # Not UTF-8: the plan record keeps its bytes (--report-only found it),
    # the reports show it as printable text.
    with open(campaign["cli"] / "report.md", encoding="utf-8") as f:
        md = f.read()
    assert "From `" + printable(campaign["ini"]) + "`: " in md
    record = read_json(campaign["cli"] / ".tfservo-plan.json")
    assert bytes.fromhex(record["file"].removeprefix("bytes:")) == campaign["ini"]


def run(args, out):
    r = subprocess.run([command("TFSERVO_RUN"), *args, "--out", out, "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return read_json(os.path.join(out, "summary.json"))


@pytest.mark.parametrize("k", range(len(HOSTILE)))
def test_effective_ini_and_summary_json_hold_the_description(campaign, k, tmp_path):
    value = campaign["values"][k]
    base = os.path.join(SOURCE_DIR, "ini", "paper", "table1_thresholds.ini")
    sets = [a for s in FAST + [FIELD + value] for a in ("--set", s)]
    first = run([base, *sets], tmp_path / "first")
    again = run([tmp_path / "first" / "effective.ini"], tmp_path / "again")
    assert first["description"] == again["description"] == value
    with open(tmp_path / "first" / "effective.ini", "rb") as a, open(tmp_path / "again" / "effective.ini", "rb") as b:
        assert a.read() == b.read()
    # trace.csv holds numbers and status words, no user text.
    with open(tmp_path / "first" / "trace.csv", newline="") as f:
        rows = list(csv.reader(f))
    status = rows[0].index("status")
    for row in rows[1:]:
        assert row[status] in ("running", "converged", "joint_limit", "target_lost", "max_frames")
        assert all(isinstance(float(c), float) for i, c in enumerate(row) if i != status)
    assert not campaign["canary"].exists()


def test_a_description_that_reads_as_a_comment_and_a_continuation_reruns(tmp_path):
    # Found by the INI fuzzer: accepted, and its effective.ini refused.
    ini = tmp_path / "found.ini"
    ini.write_text("[experiment]\nname = found\nmax_frames = 2\n"
                   "description =//starts like a comment, ends with a backslash \\ ; a comment\n"
                   "[features]\nsource = projection\n[output]\nimages = none\n")
    first = run([ini], tmp_path / "first")
    again = run([tmp_path / "first" / "effective.ini"], tmp_path / "again")
    assert first["description"] == again["description"] == "//starts like a comment, ends with a backslash \\"


def test_run_figures_title_the_run_by_its_name(tmp_path):
    base = os.path.join(SOURCE_DIR, "ini", "paper", "table1_thresholds.ini")
    run([base, "--set", "experiment.name=a-b_c.d", *[a for s in FAST for a in ("--set", s)]], tmp_path / "run")
    r = subprocess.run([command("TFSERVO_PLOT"), tmp_path / "run"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "a-b_c.d: error (P - Pd)" in svg_texts(tmp_path / "run" / "plots" / "error.svg")
