#!/usr/bin/env python3
"""A campaign run by a scheduler of one's own: the plan listed, each planned
run handed to a concurrent.futures process pool, the tables written from
the records. Dask's or Ray's executors take the same three calls.

    python3 campaign_futures.py [CAMPAIGN.ini] [--out DIR] [--workers N] [--set SECTION.KEY=VALUE]...

Writes into DIR what tfservo-campaign CAMPAIGN.ini --out DIR writes: the
run folders or runs.jsonl, campaign.csv, report.md and report.html.
"""

import argparse
import concurrent.futures
import os

import tfservo


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("campaign", nargs="?", default="campaigns/methods.ini",
                        help="campaign file (a relative path not found here is looked up in the shipped ini/)")
    parser.add_argument("--out", default="campaign_futures", help="output folder")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="processes of the pool")
    parser.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE",
                        help="override a key of the campaign file")
    args = parser.parse_args()

    # The plan, and the folder started as a campaign starts it (its plan
    # recorded, so that write_reports finds the campaign again).
    runs = tfservo.plan_campaign(args.campaign, set=args.set, out=args.out)
    print("%d runs planned into %s/" % (len(runs), args.out))

    # One task per planned run: each writes its folder, or its line of
    # runs.jsonl, exactly as the local backend would.
    with concurrent.futures.ProcessPoolExecutor(max_workers=args.workers) as pool:
        futures = [pool.submit(tfservo.run_planned, args.campaign, run.name, out=args.out, set=args.set)
                   for run in runs]
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            record = future.result()
            print("[%d/%d] %s: %s after %d frames" % (done, len(runs), record["name"], record["status"],
                                                      record["frames"]))

    result = tfservo.write_reports(args.out)
    print("%-48s %5s %s" % ("group", "runs", "success rate (95 % interval)"))
    for group in result.groups:
        low, high = group["success_interval"]
        print("%-48s %5d %.2f (%.2f-%.2f)" % (group["group"], group["runs"], group["success_rate"], low, high))
    print("tables in %s/campaign.csv, %s/report.md and %s/report.html" % (args.out, args.out, args.out))


if __name__ == "__main__":
    main()
