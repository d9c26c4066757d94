#!/usr/bin/env python3
"""Computes the md5sum of each message type the project defines from its .msg text, by genmsg's
rule, and compares it with the value the real package's generated headers carry. A definition that
drifts from the wire format (a field renamed, reordered, retyped, a constant changed) fails here.

genmsg's rule: the text hashed is the constants first ("type NAME=value", one a line, in order),
then the fields ("type name"), joined by newlines; a field whose type is another message has the
type replaced by that message's md5 (array brackets dropped), built-in types stay as written.

Usage: check_msg_md5.py <folder of the project's msg packages> <folder of Debian's msg packages>
"""
import hashlib
import os
import re
import sys

EXPECTED = {  # the real packages' values
    "livox_ros_driver2/CustomPoint": "109a3cc548bb1f96626be89a5008bd6d",
    "livox_ros_driver2/CustomMsg": "e4d6829bdfe657cb6c21a746c86b21a6",
    "mavros_msgs/AttitudeTarget": "456f3af666b22ccd0222ea053a86b548",
    "mavros_msgs/RCIn": "1c3eafdb5efbcda3c334e1788bbcfe39",
    "mavros_msgs/State": "65cd0a9fff993b062b91e354554ec7e9",
}
BUILTIN = {"bool", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32",
           "float64", "string", "time", "duration", "char", "byte"}


def find_msg(package, name, roots):
    for root in roots:
        for candidate in (os.path.join(root, package, name + ".msg"), os.path.join(root, package, "msg", name + ".msg")):
            if os.path.exists(candidate):
                return candidate
    raise SystemExit(f"{package}/{name}: no .msg file under {roots}")


def md5_of(full_type, roots, cache):
    if full_type in cache:
        return cache[full_type]
    package, name = full_type.split("/")
    constants, fields = [], []
    with open(find_msg(package, name, roots)) as f:
        for raw in f:
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            type_, rest = line.split(None, 1)
            if "=" in rest.split("#", 1)[0]:  # a constant; a string's value runs to the line's end
                cname, value = (s.strip() for s in rest.split("=", 1))
                if type_ != "string":
                    value = value.split("#", 1)[0].strip()
                constants.append(f"{type_} {cname}={value}")
                continue
            fname = rest.split("#", 1)[0].strip()
            base = re.sub(r"\[\d*\]$", "", type_)
            if base in BUILTIN:
                fields.append(f"{type_} {fname}")
            else:
                if base == "Header":
                    base = "std_msgs/Header"
                elif "/" not in base:
                    base = f"{package}/{base}"
                fields.append(f"{md5_of(base, roots, cache)} {fname}")
    cache[full_type] = hashlib.md5("\n".join(constants + fields).encode()).hexdigest()
    return cache[full_type]


def main():
    roots = sys.argv[1:]
    cache = {}
    failed = 0
    for full_type, expected in EXPECTED.items():
        got = md5_of(full_type, roots, cache)
        ok = got == expected
        failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {full_type}: {got}" + ("" if ok else f" (the real package's: {expected})"))
    # The rule itself, checked on Debian's own definitions against their published md5s.
    for full_type, expected in {"std_msgs/Header": "2176decaecbce78abc3b96ef049fabed",
                                "geometry_msgs/Quaternion": "a779879fadf0160734f906b8c19c7004",
                                "sensor_msgs/Imu": "6a62c6daae103f4ff57a132d6f95cec2"}.items():
        got = md5_of(full_type, roots, cache)
        failed += got != expected
        print(f"{'ok  ' if got == expected else 'FAIL'} {full_type} (Debian's): {got}")
    print(f"{len(EXPECTED) + 3 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
