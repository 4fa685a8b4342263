#!/usr/bin/python3
"""Adds the stage files' checksums to a model folder's manifest.json (for a folder written before
hitmm recorded them): "checksums": {file: FNV-1a 64 of the file, 16 hex digits}.

    /usr/bin/python3 scripts/add_model_checksums.py models/default
"""
import json
import os
import sys

FNV_OFFSET = 0xCBF29CE484222325
FNV_PRIME = 0x100000001B3
MASK = (1 << 64) - 1


def fnv1a64_hex(data: bytes) -> str:
    value = FNV_OFFSET
    for byte in data:
        value = ((value ^ byte) * FNV_PRIME) & MASK
    return f"{value:016x}"


def main(folder: str) -> None:
    manifest_path = os.path.join(folder, "manifest.json")
    with open(manifest_path, encoding="utf-8") as f:
        manifest = json.load(f)
    checksums = {}
    for name in manifest["stages"].values():
        with open(os.path.join(folder, name), "rb") as f:
            checksums[name] = fnv1a64_hex(f.read())
    manifest["checksums"] = checksums
    temp = manifest_path + ".tmp"
    with open(temp, "w", encoding="utf-8") as f:
        json.dump(manifest, f, indent=2)
        f.write("\n")
    os.replace(temp, manifest_path)
    print(f"{manifest_path}: checksums of {len(checksums)} stage files")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: add_model_checksums.py MODEL_FOLDER")
    main(sys.argv[1])
