#!/usr/bin/env python3
"""bench-illusion at several sizes, one process per shape, size and repetition.

Each measured process reads its shape from a cache file made by an earlier
process (bench-illusion --cache DIR --generate), so that its peak memory is
the chain's (and the baselines'), not the shape generator's. The table gives
medians over the repetitions (the repetitions of one configuration run one
after another; the sizes and shapes in turn). Not a test.

    xvfb-run -a -s "-screen 0 1920x1080x24" \\
        python3 Testing/Benchmarks/bench_illusion_sizes.py --repeat 3 \\
        --sizes 10000,100000 --shapes scanned-organic,bevelled-part
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile

COLUMNS = [
    ("curves", "curves", "{:.0f}"),
    ("crest-lines", "crest lines s", "{:.2f}"),
    ("propagate", "propagate s", "{:.2f}"),
    ("orient", "orient s", "{:.2f}"),
    ("flow-adjust", "flow adjust s", "{:.2f}"),
    ("render", "render s", "{:.2f}"),
    ("total", "total s", "{:.2f}"),
    ("peak-chain-MiB", "peak MiB", "{:.0f}"),
]
BASELINE_COLUMNS = [
    ("propagate-alone", "propagate alone s", "{:.2f}"),
    ("curve-share", "curves / propagate", "{:.1%}"),
    ("propagate-solve", "its solve s", "{:.2f}"),
    ("propagate-iterations", "CG its", "{:.0f}"),
    ("smoothest", "no curves s", "{:.2f}"),
    ("smoothest-iterations", "no-curve its", "{:.0f}"),
    ("torus-ratio", "/ torus", "{:.2f}"),
    ("plain-first-frame", "plain frame s", "{:.2f}"),
]


def run(command):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.stderr.write(done.stderr)
        raise SystemExit("failed: " + " ".join(command))
    return done.stdout


def parse(output):
    for line in output.splitlines():
        if line.startswith("result "):
            values = {}
            for item in line.split()[1:]:
                key, value = item.split("=", 1)
                try:
                    values[key] = float(value)
                except ValueError:
                    values[key] = value
            if "propagate-alone" in values:
                values["curve-share"] = values["propagate-curves"] / values["propagate-alone"]
                values["torus-ratio"] = values["propagate-alone"] / values["torus"]
            return values
    raise SystemExit("no result line in:\n" + output)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", default="build/bin/bench-illusion")
    parser.add_argument("--sizes", default="10000,100000,1000000")
    parser.add_argument("--shapes", default="scanned-organic,bevelled-part")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--size", default="1920x1080", help="image size WxH")
    parser.add_argument("--cache", default=None, help="folder for the generated shapes")
    parser.add_argument("--no-baselines", action="store_true")
    args = parser.parse_args()
    cache = args.cache or os.path.join(tempfile.gettempdir(), "bench-illusion-shapes")
    os.makedirs(cache, exist_ok=True)
    columns = COLUMNS + ([] if args.no_baselines else BASELINE_COLUMNS)
    rows = []
    for size in [int(s) for s in args.sizes.split(",")]:
        for shape in args.shapes.split(","):
            base = [args.bin, "--vertices", str(size), "--shape", shape, "--cache", cache]
            run(base + ["--generate"])
            results = []
            for _ in range(args.repeat):
                output = run(base + ["--size", args.size] +
                             ([] if args.no_baselines else ["--baselines"]))
                sys.stdout.write(output)
                sys.stdout.flush()
                results.append(parse(output))
            row = {"shape": shape, "vertices": results[0]["vertices"]}
            for key, _, _ in columns:
                row[key] = statistics.median(r[key] for r in results if key in r)
            rows.append(row)
    print("\nmedians of %d runs, image %s" % (args.repeat, args.size))
    print("| shape | vertices | " + " | ".join(title for _, title, _ in columns) + " |")
    print("|---|---|" + "---|" * len(columns))
    for row in rows:
        cells = [fmt.format(row[key]) for key, _, fmt in columns]
        print("| %s | %d | %s |" % (row["shape"], row["vertices"], " | ".join(cells)))


if __name__ == "__main__":
    main()
