#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets from the repository's own inputs:

  parse_text  every string literal of derivation/tests/canonical.rs (expressions and their
              canonical forms)
  lagrangian  the inside of every `lagrangian! { ... }` block in model/src/models/*.rs and in
              the compile-fail cases tests/compile-fail/ui/*.rs
  csv         the fixtures' CSV files and every CSV-looking string literal of the readers' tests
  config      model/cli/examples/parameters.toml and every TOML string literal of the config
              and CLI tests

Usage: fuzz/seeds/extract.py OUT_DIR   (writes OUT_DIR/<target>/seed-NNN)
"""
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STRING = re.compile(r'"((?:[^"\\]|\\.)*)"', re.S)


def rust_strings(path):
    text = open(os.path.join(ROOT, path), encoding="utf-8").read()
    out = []
    for m in STRING.finditer(text):
        s = m.group(1)
        s = s.replace("\\\n", "")
        s = re.sub(r"\\n", "\n", s)
        s = re.sub(r"\\t", "\t", s)
        s = re.sub(r"\\r", "\r", s)
        s = re.sub(r"\\u\{([0-9a-fA-F]+)\}", lambda u: chr(int(u.group(1), 16)), s)
        s = s.replace('\\"', '"').replace("\\\\", "\\")
        out.append(s)
    return out


def blocks(path):
    text = open(os.path.join(ROOT, path), encoding="utf-8").read()
    out = []
    for m in re.finditer(r"lagrangian!\s*\{", text):
        depth, i = 1, m.end()
        while depth and i < len(text):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        out.append(text[m.end():i - 1])
    return out


def generated_csv():
    """Well-formed inputs of each reader, small enough for the fuzzer: a sampled input/output
    record (spectra), a damped 1-DOF frequency response (fit) and an acceleration record."""
    import cmath
    import math
    rec = "time_s,input_m_s2,output_rad\n" + "".join(
        "%.6f,%.6f,%.6f\n" % (k / 64, math.sin(k / 3), 0.1 * math.sin(k / 3 - 0.4))
        for k in range(80))
    frf = "frequency_hz,real,imag\n"
    for k in range(1, 41):
        f = k / 4
        w, wn = 2 * math.pi * f, 2 * math.pi * 5
        h = -0.02 / complex(wn * wn - w * w, 2 * 0.19 * wn * w)
        frf += "%g,%.6e,%.6e\n" % (f, h.real, h.imag)
    acc = "time_s,acceleration_m_s2\n" + "".join(
        "%g,%g\n" % (k / 100, 9.8 * math.sin(k / 5)) for k in range(50))
    return [rec, frf, acc]


def write(out_dir, target, items):
    d = os.path.join(out_dir, target)
    os.makedirs(d, exist_ok=True)
    seen = set()
    for s in items:
        if not s.strip() or s in seen:
            continue
        seen.add(s)
        with open(os.path.join(d, "seed-%03d" % len(seen)), "w", encoding="utf-8") as f:
            f.write(s)
    print(target, len(seen))


def main():
    out = sys.argv[1]
    write(out, "parse_text", rust_strings("derivation/tests/canonical.rs"))
    lag = []
    for p in sorted(glob.glob(os.path.join(ROOT, "model/src/models/*.rs"))
                    + glob.glob(os.path.join(ROOT, "tests/compile-fail/ui/*.rs"))):
        lag += blocks(os.path.relpath(p, ROOT))
    write(out, "lagrangian", lag)
    csv = [open(p, encoding="utf-8").read()
           for p in sorted(glob.glob(os.path.join(ROOT, "model/**/fixtures/*.csv"), recursive=True))]
    for p in ["model/src/analysis/csv.rs", "model/src/analysis/fit/error.rs",
              "model/src/analysis/fit/data.rs", "model/src/analysis/simulate/record.rs"]:
        csv += [s for s in rust_strings(p) if "\n" in s and ("," in s or ";" in s or "\t" in s)]
    csv += generated_csv()
    write(out, "csv", csv)
    toml = [open(os.path.join(ROOT, "model/cli/examples/parameters.toml"), encoding="utf-8").read()]
    for p in ["model/cli/src/config.rs", "model/cli/tests/cli.rs"]:
        toml += [s for s in rust_strings(p) if re.search(r"^\[\w", s) and "\n" in s]
    write(out, "config", toml)


main()
