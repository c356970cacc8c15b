#!/usr/bin/env python3
"""points.ply (nvd gt's, binary or ascii, with normals) -> the same points as .xyz, no normals:
the bare cloud a scanner gives. Usage: strip_normals.py IN.ply OUT.xyz (standard library only)."""
import struct
import sys

TYPES = {"float": "f", "float32": "f", "double": "d", "float64": "d", "int": "i", "int32": "i",
         "uint": "I", "uint32": "I", "uchar": "B", "uint8": "B", "char": "b", "int8": "b",
         "short": "h", "int16": "h", "ushort": "H", "uint16": "H"}


def read_xyz(path):
    with open(path, "rb") as f:
        if f.readline().strip() != b"ply":
            sys.exit(f"strip_normals: {path}: not a PLY file")
        fmt, count, props, in_vertex = None, 0, [], False
        while True:
            line = f.readline()
            if not line:
                sys.exit(f"strip_normals: {path}: the header has no end_header")
            words = line.decode("ascii", "replace").split()
            if not words:
                continue
            if words[0] == "format":
                fmt = words[1]
            elif words[0] == "element":
                in_vertex = words[1] == "vertex"
                if in_vertex:
                    count = int(words[2])
            elif words[0] == "property" and in_vertex:
                if words[1] == "list":
                    sys.exit(f"strip_normals: {path}: list properties on vertices are not supported")
                props.append((words[2], TYPES[words[1]]))
            elif words[0] == "end_header":
                break
        names = [n for n, _ in props]
        at = [names.index(c) for c in "xyz"]
        if fmt == "ascii":
            rows = [f.readline().split() for _ in range(count)]
            return [[float(r[i]) for i in at] for r in rows]
        record = struct.Struct(("<" if fmt == "binary_little_endian" else ">") + "".join(t for _, t in props))
        body = f.read(record.size * count)
        if len(body) < record.size * count:
            sys.exit(f"strip_normals: {path}: truncated")
        return [[v[i] for i in at] for v in record.iter_unpack(body)]


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[2], "w") as out:
        for p in read_xyz(sys.argv[1]):
            out.write("%.9g %.9g %.9g\n" % tuple(p))
