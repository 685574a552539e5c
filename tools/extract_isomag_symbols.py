#!/usr/bin/env python3
"""Extracts the numbers and symbols of the 1651 magnetic space-group types from Stokes and Campbell's ISO-MAG
table (iso-magnetic_table_bns.txt, listed in BNS order = UNI order) into a tab-separated table:

    uni  bns_number  bns_symbol  og_number  og_symbol  uni_symbol

    python3 tools/extract_isomag_symbols.py iso-magnetic_table_bns.txt > tests/data/magnetic/isomag_symbols.tsv
"""
import sys

rows = []
for line in open(sys.argv[1], encoding="utf-8"):
    if not line.startswith("UNI: "):
        continue
    f = line.split()  # UNI: <n> <uni symbol> BNS: <n> <symbol> OG: <n> <symbol>
    if len(f) != 9 or f[3] != "BNS:" or f[6] != "OG:":
        sys.exit("unexpected line: " + line.strip())
    rows.append((f[4], f[5], f[7], f[8], f[2]))
if len(rows) != 1651:
    sys.exit("expected 1651 groups, found %d" % len(rows))
print("# uni\tbns_number\tbns_symbol\tog_number\tog_symbol\tuni_symbol")
for i, r in enumerate(rows, 1):
    print("\t".join((str(i),) + r))
