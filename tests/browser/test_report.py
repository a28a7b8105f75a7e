"""report.html in a real headless Chromium (Debian's chromium, driven over
the DevTools protocol: cdp.py): it loads from file:// with no console error
and no request, its runs table is runs.jsonl's, its filters give report.md's
counts, its sort orders, its URL state reopens a view, its rerun command is
report.md's and reproduces the run, and its figures show; its first screen is
the verdict, a matrix sortable from the keyboard, the success figure beside
it, and no page scrolls sideways at 1280 px."""

import io
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import urllib.parse

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))
from cdp import Browser  # noqa: E402

DATA = os.path.join(os.path.dirname(__file__), "data")


def command(name):
    path = os.environ.get(name)
    if not path:
        pytest.fail(name + " is not set: run the browser tests through ctest")
    return path


def ran(tmp_path_factory, name):
    """The campaign tests/browser/data/NAME_campaign.ini, run: its folder."""
    out = tmp_path_factory.mktemp(name) / "out"
    subprocess.run([command("TFSERVO_CAMPAIGN"), os.path.join(DATA, name + "_campaign.ini"), "-o", str(out), "-q"],
                   check=True)
    return out


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    """The summary-only test campaign, run once: its folder."""
    return ran(tmp_path_factory, "report")


@pytest.fixture(scope="module")
def verdict_campaign(tmp_path_factory):
    """A campaign of two robots, two tasks, a perturbation and every kind of start: its folder."""
    return ran(tmp_path_factory, "verdict")


@pytest.fixture(scope="module")
def browser():
    with Browser() as b:
        yield b


def runs_of(folder):
    """runs.jsonl's records in plan order (its lines are in the order the runs
    ended; the test campaigns' names sort in plan order)."""
    with open(folder / "runs.jsonl") as f:
        return sorted((json.loads(line) for line in f if line.strip()), key=lambda r: r["name"])


def url(folder, state=""):
    return "file://" + urllib.parse.quote(str(folder / "report.html")) + ("#" + state if state else "")


def open_report(browser, folder, state=""):
    browser.open(url(folder, state))
    assert browser.console_errors() == []


def table_rows(browser):
    """The runs table's rows on this page: name and cells' text."""
    return browser.evaluate(
        "Array.from(document.querySelectorAll('#runs-table tbody tr'), r => "
        "[r.querySelector('th').textContent, ...Array.from(r.querySelectorAll('td'), d => d.textContent)])")


def all_rows(browser):
    """Every row of the view, page after page (the Next button)."""
    rows = table_rows(browser)
    while not browser.evaluate("document.getElementById('p-next').disabled"):
        browser.evaluate("document.getElementById('p-next').click()")
        rows += table_rows(browser)
    return rows


def choose(browser, select, value):
    """A select set as a user does: its value, then its change event."""
    browser.evaluate(
        f"(() => {{ const s = document.getElementById({json.dumps(select)}); s.value = {json.dumps(value)}; "
        "s.dispatchEvent(new Event('change')); })()")


def status_counts_in_report_md(folder):
    """The statuses column of report.md's group table, summed over the groups."""
    counts = {}
    with open(folder / "report.md") as f:
        section = f.read().split("## Statistics per group")[1].split("\n## ")[0]
        for line in section.splitlines():
            if line.startswith("| random."):
                for part in line.rstrip(" |\n").split("|")[-1].split(","):
                    status, n = part.split()
                    counts[status] = counts.get(status, 0) + int(n)
    return counts


def test_loads_from_file_without_errors_or_requests(campaign, browser):
    page = url(campaign)
    open_report(browser, campaign)
    assert browser.requests() == [page]
    n = len(runs_of(campaign))
    assert browser.evaluate("document.getElementById('runs-count').textContent").startswith(f"{n} runs")
    assert browser.evaluate("document.getElementById('filters').hidden") is False
    # The figures are inline, with ids of their own.
    assert browser.evaluate("document.querySelectorAll('figure svg').length") == 3
    ids = browser.evaluate("Array.from(document.querySelectorAll('[id]'), e => e.id)")
    assert len(ids) == len(set(ids))


def test_runs_table_has_exactly_the_runs_of_runs_jsonl(campaign, browser):
    open_report(browser, campaign, "size=25")
    runs = runs_of(campaign)
    rows = all_rows(browser)
    assert [r[0] for r in rows] == [r["name"] for r in runs]
    for row, run in zip(rows, runs):
        assert row[3].split(":")[0] == run["status"]
        assert int(row[4]) == run["frames"]
        assert float(row[6]) == pytest.approx(run["min_limit_margin"], abs=5e-5)
        assert row[7] == " ".join(str(j) for j in run["joints_at_limit"])


def test_filter_by_status_gives_report_md_counts(campaign, browser):
    open_report(browser, campaign)
    counts = status_counts_in_report_md(campaign)
    assert sum(counts.values()) == len(runs_of(campaign)) and len(counts) >= 2
    for status, n in counts.items():
        choose(browser, "f-status", status)
        text = browser.evaluate("document.getElementById('runs-count').textContent")
        assert text.startswith(f"{n} of {len(runs_of(campaign))} runs match"), text
        rows = all_rows(browser)
        assert len(rows) == n and {r[3].split(":")[0] for r in rows} == {status}
        assert f"status={status}" in browser.evaluate("location.hash")


def test_sort_by_frames_from_the_keyboard(campaign, browser):
    open_report(browser, campaign, "size=500")
    frames = [r["frames"] for r in runs_of(campaign)]
    browser.evaluate("document.querySelector('th[data-key=frames] button').focus()")
    browser.key("Enter", "Enter", 13, "\r")
    shown = [int(r[4]) for r in table_rows(browser)]
    assert shown == sorted(frames)
    assert browser.evaluate("document.querySelector('th[data-key=frames]').getAttribute('aria-sort')") == "ascending"
    browser.key("Enter", "Enter", 13, "\r")
    assert [int(r[4]) for r in table_rows(browser)] == sorted(frames, reverse=True)
    assert "sort=frames" in browser.evaluate("location.hash") and "dir=desc" in browser.evaluate("location.hash")


def test_url_with_a_filter_state_opens_that_view(campaign, browser):
    runs = runs_of(campaign)
    groups = list(dict.fromkeys(r["group"] for r in runs))
    wanted = [r for r in runs if r["group"] == groups[0] and r["status"] == "joint_limit"
              and 0 <= r["min_limit_margin"] <= 0.5 and "robot.q_init" in " ".join(r["overrides"])]
    wanted.sort(key=lambda r: -r["frames"])  # stable: ties in plan order
    assert len(wanted) >= 2
    open_report(browser, campaign, "group=0&status=joint_limit&q=robot.q_init&col=margin&min=0&max=0.5"
                "&sort=frames&dir=desc&size=25")
    assert [r[0] for r in all_rows(browser)] == [r["name"] for r in wanted]
    values = browser.evaluate("['f-group', 'f-status', 'f-q', 'f-col', 'f-min', 'f-max', 'f-size']"
                              ".map(id => document.getElementById(id).value)")
    assert values == ["0", "joint_limit", "robot.q_init", "margin", "0", "0.5", "25"]
    assert browser.evaluate("document.querySelector('th[data-key=frames]').getAttribute('aria-sort')") == \
        "descending"


def test_rerun_command_is_report_md_s_and_reproduces_the_run(campaign, browser, tmp_path):
    with open(campaign / "report.md") as f:
        md = f.read()
    name, status, frames, md_command = re.search(
        r"^- (\S+): (\w+) after (\d+) frames.*\n  `(tfservo-run [^`]+)`", md, re.M).groups()
    open_report(browser, campaign, "q=" + urllib.parse.quote(name))
    assert [r[0] for r in table_rows(browser)] == [name]
    page_command = browser.evaluate("document.querySelector('#runs-table code.rerun').textContent")
    assert page_command == md_command
    words = shlex.split(page_command)
    assert words[0] == "tfservo-run"
    subprocess.run([command("TFSERVO_RUN")] + words[1:] + ["--quiet", "--out", str(tmp_path / name)], check=True)
    with open(tmp_path / name / "summary.json") as f:
        summary = json.load(f)
    assert (summary["status"], summary["frames"]) == (status, int(frames))


def test_copy_button_puts_the_rerun_command_on_the_clipboard(campaign, browser):
    browser.call("Browser.grantPermissions", permissions=["clipboardReadWrite", "clipboardSanitizedWrite"])
    open_report(browser, campaign, "status=joint_limit")
    browser.evaluate("document.querySelector('#runs-table details').open = true")
    browser.evaluate("document.querySelector('#runs-table button.copy').focus()")
    browser.key("Enter", "Enter", 13, "\r")
    shown = browser.evaluate("document.querySelector('#runs-table code.rerun').textContent")
    assert browser.evaluate("navigator.clipboard.readText()") == shown
    assert browser.evaluate("document.querySelector('#runs-table button.copy').textContent") == "Copied"
    assert " --set experiment.name=" in shown


def test_paired_list_link_shows_those_starts(campaign, browser):
    open_report(browser, campaign)
    data = browser.evaluate("JSON.parse(document.getElementById('tfservo-data').textContent).pairs")
    p = next(k for k, pair in enumerate(data) if pair["b_only"])
    browser.evaluate(f"document.querySelector('a[href=\"report.html#pair={p}b\"]').click()")
    rows = all_rows(browser)
    runs = runs_of(campaign)
    groups = list(dict.fromkeys(r["group"] for r in runs))
    of = {g: [r for r in runs if r["group"] == g] for g in groups}
    a, b = of[groups[data[p]["a"]]], of[groups[data[p]["b"]]]
    wanted = {a[s]["name"] for s in data[p]["b_only"]} | {b[s]["name"] for s in data[p]["b_only"]}
    assert {r[0] for r in rows} == wanted and len(rows) == 2 * len(data[p]["b_only"])
    solved = lambda r: r["status"] == "converged" and r["min_limit_margin"] > 0  # noqa: E731
    assert all(solved(b[s]) and not solved(a[s]) for s in data[p]["b_only"])


def test_screenshot_shows_the_success_rate_figure(campaign, browser, tmp_path):
    import matplotlib.image

    open_report(browser, campaign)
    page = matplotlib.image.imread(io.BytesIO(browser.screenshot()), format="png")
    assert page.std() > 0.05
    box = browser.evaluate(
        "(() => { const r = document.getElementById('figure-success-rate').getBoundingClientRect(); "
        "return {x: r.x + scrollX, y: r.y + scrollY, width: r.width, height: r.height}; })()")
    assert box["width"] > 400 and box["height"] > 300
    png = browser.screenshot(box)
    (tmp_path / "success_rate.png").write_bytes(png)
    figure = matplotlib.image.imread(io.BytesIO(png), format="png")[..., :3]
    # gnuplot's first colour (#9400d3): the points and their whiskers.
    violet = np.all(np.abs(figure - np.array([0x94, 0x00, 0xD3]) / 255) < 0.12, axis=-1)
    assert violet.sum() > 200, violet.sum()
    dark = figure.mean(axis=-1) < 0.5
    assert dark.sum() > 2000  # the axes, the ticks and the group names


def test_tables_and_figures_read_without_javascript(campaign):
    with Browser(javascript=False) as b:
        b.open(url(campaign))
        html = b.page("DOM.getOuterHTML", nodeId=b.page("DOM.getDocument")["root"]["nodeId"])["outerHTML"]
    runs = runs_of(campaign)
    assert html.count("<figure") == 3 and html.count("<svg") == 3
    assert len(re.findall(r'<form id="filters" class="filters" hidden', html)) == 1
    body = html.split('<table id="runs-table">')[1].split("</table>")[0]
    assert body.count("<tr>") == 1 + min(100, len(runs))
    groups = html.split('id="statistics-per-group"')[1].split("</table>")[0]
    assert groups.count('<th scope="row">random.') == len({r["group"] for r in runs})


def test_report_only_writes_the_reports_again_with_run_links(tmp_path):
    out = tmp_path / "full"
    campaign_exe = command("TFSERVO_CAMPAIGN")
    subprocess.run([campaign_exe, os.path.join(DATA, "full_campaign.ini"), "-o", str(out), "-q"], check=True)
    first = (out / "report.html").read_text()
    for f in ("report.html", "report.md", "campaign.csv"):
        (out / f).unlink()
    shutil.rmtree(out / "plots")
    moved = tmp_path / "elsewhere"
    moved.mkdir()
    subprocess.run([campaign_exe, "--report-only", str(out)], check=True, cwd=moved)
    again = (out / "report.html").read_text()
    data = lambda t: t.split('id="tfservo-data">')[1].split("</script>")[0]  # noqa: E731
    assert data(again) == data(first)
    assert "read back from the campaign folder" in (out / "report.md").read_text()
    assert again.count("<figure") == first.count("<figure") == 3
    with Browser() as b:
        open_report(b, out)
        assert b.requests() == [url(out)]
        links = b.evaluate(
            "Array.from(document.querySelectorAll('#runs-table tbody a'), a => decodeURIComponent(a.href))")
    names = sorted(p.name for p in out.iterdir() if (p / "summary.json").exists())
    assert len(names) == 2
    files = {urllib.parse.urlparse(link).path for link in links}
    for name in names:
        for part in ("summary.json", "trace.csv", "effective.ini", f"{name}.rawlog", "plots/error.png"):
            assert str(out / name / part) in files
    assert all(os.path.exists(f) for f in files)


def test_report_only_refuses_what_is_no_campaign_folder(tmp_path):
    result = subprocess.run([command("TFSERVO_CAMPAIGN"), "--report-only", str(tmp_path)], capture_output=True,
                            text=True)
    assert result.returncode == 2
    assert "--report-only" in result.stderr and ".tfservo-plan.json" in result.stderr
    # A campaign whose file changed since it ran: its records are not the plan's runs.
    ini = tmp_path / "c.ini"
    text = open(os.path.join(DATA, "report_campaign.ini")).read().replace("../../../ini/", os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "ini") + "/")
    ini.write_text(text.replace("count = 30", "count = 2"))
    subprocess.run([command("TFSERVO_CAMPAIGN"), str(ini), "-o", str(tmp_path / "o"), "-q"], check=True)
    ini.write_text(text.replace("count = 30", "count = 3"))
    result = subprocess.run([command("TFSERVO_CAMPAIGN"), "--report-only", str(tmp_path / "o")],
                            capture_output=True, text=True)
    assert result.returncode == 2 and "--resume-changed" in result.stderr
    assert not (tmp_path / "o" / "report.html.tmp").exists()


def verdict_rows(browser):
    """The verdict's rows: each cell's text, and the value it sorts by (None: no finished run)."""
    return browser.evaluate(
        "Array.from(document.querySelectorAll('#verdict-matrix tbody tr'), r => Array.from(r.cells, c => "
        "[c.textContent, c.dataset.value === undefined ? null : Number(c.dataset.value)]))")


def test_the_first_screen_is_the_verdict_with_the_success_figure_beside_it(campaign, browser):
    open_report(browser, campaign)
    first = browser.evaluate("document.querySelector('main section h2').textContent")
    assert first == "Verdict"
    heads = browser.evaluate("Array.from(document.querySelectorAll('#verdict-matrix thead th'), t => t.textContent)")
    assert heads == ["strategy", "near_limits"]  # one robot, task, perturbation and start kind
    rows = verdict_rows(browser)
    assert [r[0][0] for r in rows] == ["none", "thresholds", "none + sns"]
    # Each cell is its group's rate counted from runs.jsonl.
    runs = runs_of(campaign)
    groups = {"none": "random.near_limits controller.secondary=none",
              "thresholds": "random.near_limits controller.secondary=thresholds",
              "none + sns": "random.near_limits_sns controller.limits=sns controller.secondary=none"}
    for row in rows:
        mine = [r for r in runs if r["group"] == groups[row[0][0]]]
        finished = [r for r in mine if r["status"] in ("converged", "joint_limit", "target_lost", "max_frames")]
        solved = [r for r in finished if r["status"] == "converged" and r["min_limit_margin"] > 0]
        assert row[1][1] == pytest.approx(len(solved) / len(finished), abs=1e-15)
        assert row[1][0].startswith("%.1f %%" % (100 * len(solved) / len(finished)))
        assert row[1][0].endswith(f"{len(finished)} runs") or row[1][0].endswith(f"{len(finished)} runs, best")
    best = max(r[1][1] for r in rows)
    assert [r[1][0].endswith(", best") for r in rows] == [r[1][1] == best for r in rows]
    box = lambda selector: browser.evaluate(  # noqa: E731
        f"(() => {{ const r = document.querySelector({json.dumps(selector)}).getBoundingClientRect(); "
        "return {left: r.left, right: r.right, top: r.top, bottom: r.bottom}; })()")
    height = browser.evaluate("innerHeight")
    matrix, figure = box("#verdict-matrix"), box("#figure-success-rate")
    assert matrix["bottom"] < height and figure["top"] < height
    assert figure["left"] >= matrix["right"], (matrix, figure)


def test_the_verdict_sorts_from_the_keyboard(verdict_campaign, browser):
    open_report(browser, verdict_campaign)
    heads = browser.evaluate("Array.from(document.querySelectorAll('#verdict-matrix thead th'), t => t.textContent)")
    assert heads == ["robot", "task", "perturbation", "strategy", "listed", "uniform", "near_limits",
                     "near_singularity", "grid"]
    rows = verdict_rows(browser)
    robots = [r[0][0] for r in rows]
    assert set(robots) == {"afma6", "panda"} and {r[1][0] for r in rows} == {"point", "line"}
    assert {r[2][0] for r in rows} == {"none", "experiment.latency_frames=2"}
    assert {r[3][0] for r in rows} >= {"none", "thresholds", "none + sns", "none + moveit_servo"}
    column = heads.index("uniform")

    def press_enter_on(k):
        browser.evaluate(f"document.querySelectorAll('#verdict-matrix thead th button')[{k}].focus()")
        browser.key("Enter", "Enter", 13, "\r")

    values = [r[column][1] for r in rows]
    known = sorted(v for v in values if v is not None)
    press_enter_on(column)
    assert [r[column][1] for r in verdict_rows(browser)] == known + [None] * (len(values) - len(known))
    sort = "document.querySelectorAll('#verdict-matrix thead th')[%d].getAttribute('aria-sort')"
    assert browser.evaluate(sort % column) == "ascending"
    press_enter_on(column)
    assert [r[column][1] for r in verdict_rows(browser)] == known[::-1] + [None] * (len(values) - len(known))
    assert browser.evaluate(sort % column) == "descending"
    press_enter_on(3)  # by strategy, its words
    strategies = [r[3][0] for r in verdict_rows(browser)]
    assert strategies == sorted(strategies)
    assert browser.evaluate(sort % column) == "none" and browser.evaluate(sort % 3) == "ascending"


@pytest.mark.parametrize("which", ["campaign", "verdict_campaign"])
def test_no_page_scrolls_sideways_at_1280_px(which, request, browser):
    folder = request.getfixturevalue(which)
    open_report(browser, folder)
    assert browser.evaluate("innerWidth") == 1280
    assert browser.evaluate("document.scrollingElement.scrollWidth") <= 1280
    # The matrix itself reads whole, without a scroll bar of its own.
    assert browser.evaluate(
        "(() => { const t = document.getElementById('verdict-matrix'); "
        "return t.offsetWidth <= t.parentElement.clientWidth; })()")
