#!/usr/bin/env python3
"""report.html of a big campaign, measured: the time tfservo-campaign
--report-only takes to write the reports (its own log line: the plan apart),
the page's size, and in headless Chromium (tests/browser/cdp.py) the time to
DOMContentLoaded, then the time a status filter, a text search, a range and a
sort take to show their view (each from the event to the table drawn: the
page draws synchronously).

  bench_report.py CAMPAIGN_DIR [--campaign tfservo-campaign] [--repeat 3]

CAMPAIGN_DIR is a finished campaign's folder, e.g. the 88,000 runs of
`tfservo-campaign ini/campaigns/strategies.ini -o out/strategies`."""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import urllib.parse

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "browser"))
from cdp import Browser  # noqa: E402


def timed_change(browser, select, value):
    return browser.evaluate(
        f"(() => {{ const s = document.getElementById({json.dumps(select)}); s.value = {json.dumps(value)}; "
        "const t = performance.now(); s.dispatchEvent(new Event('change')); return performance.now() - t; })()")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder")
    parser.add_argument("--campaign", default="tfservo-campaign")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    folder = os.path.abspath(args.folder)

    written, planned = [], []
    for _ in range(args.repeat):
        log = subprocess.run([args.campaign, "--report-only", folder], capture_output=True, text=True, check=True)
        m = re.search(r"planned in ([\d.]+) s, (\d+) records read and checked in ([\d.]+) s, reports written in "
                      r"([\d.]+) s", log.stdout + log.stderr)
        planned.append(float(m.group(1)) + float(m.group(3)))
        written.append(float(m.group(4)))
        runs = int(m.group(2))
    page = os.path.join(folder, "report.html")
    size = os.path.getsize(page)
    print(f"{runs} runs: reports written in {min(written):.2f} s (best of {args.repeat}; before them, "
          f"--report-only plans the campaign and reads its records in {min(planned):.2f} s), report.html {size / 1e6:.1f} MB")

    url = "file://" + urllib.parse.quote(page)
    loads, filters, searches, ranges, sorts = [], [], [], [], []
    with Browser() as b:
        for _ in range(args.repeat):
            b.open(url)
            loads.append(b.evaluate("performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd"))
            statuses = b.evaluate("Array.from(document.getElementById('f-status').options, o => o.value)")
            rare = statuses[-1]
            filters.append(timed_change(b, "f-status", rare))
            timed_change(b, "f-status", "")
            searches.append(b.evaluate(
                "(() => { const i = document.getElementById('f-q'); i.value = 'secondary=thresholds'; "
                "const t = performance.now(); i.dispatchEvent(new Event('input')); "
                "return new Promise(r => setTimeout(() => r(performance.now() - t - 120), 120)); })()"))
            ranges.append(b.evaluate(
                "(() => { document.getElementById('f-col').value = 'margin'; "
                "const i = document.getElementById('f-max'); i.value = '0.01'; const t = performance.now(); "
                "i.dispatchEvent(new Event('input')); "
                "return new Promise(r => setTimeout(() => r(performance.now() - t - 120), 120)); })()"))
            sorts.append(b.evaluate(
                "(() => { const t = performance.now(); document.querySelector('th[data-key=frames] button').click();"
                " return performance.now() - t; })()"))
            assert b.console_errors() == [], b.console_errors()
    med = statistics.median
    print(f"DOMContentLoaded {med(loads):.0f} ms (median of {args.repeat}); status filter ({rare}) {med(filters):.0f} ms, "
          f"text search {med(searches):.0f} ms (first: {searches[0]:.0f}), range {med(ranges):.0f} ms, "
          f"sort by frames {med(sorts):.0f} ms")


if __name__ == "__main__":
    main()
