"""vtu_read.py - a small reader of the VTU files ancf writes, standard
library only, for the tests: ASCII, and binary with the arrays appended
raw and zlib-compressed (VTK's vtkZLibDataCompressor layout, UInt64
headers: block count, block size, last block size, compressed sizes, then
the blocks). It is written from the VTK XML file-format description, not
from ancf's writer, so that the tests check the files against the format.

read_vtu(path) -> dict with 'npoints', 'ncells', and 'arrays': section ->
{name: (components, list of values)}, sections 'Points', 'Cells',
'PointData', 'CellData', 'FieldData'.
"""
import re
import struct
import zlib

TYPES = {"Float64": ("d", 8), "Float32": ("f", 4), "Int64": ("q", 8),
         "Int32": ("i", 4), "UInt8": ("B", 1), "UInt64": ("Q", 8)}


def _attrs(tag):
    return dict(re.findall(r'(\w+)="([^"]*)"', tag))


def _decode_appended(raw, offset, dtype, order, header):
    hfmt, hsize = TYPES[header]
    at = offset
    nblocks, = struct.unpack(order + hfmt, raw[at:at + hsize])
    sizes = struct.unpack(order + hfmt * (3 + nblocks),
                          raw[at:at + hsize * (3 + nblocks)])
    at += hsize * (3 + nblocks)
    data = b""
    for b in range(nblocks):
        n = sizes[3 + b]
        data += zlib.decompress(raw[at:at + n])
        at += n
    fmt, size = TYPES[dtype]
    return list(struct.unpack(order + fmt * (len(data) // size), data))


def read_vtu(path):
    blob = open(path, "rb").read()
    cut = blob.find(b"<AppendedData")
    head = blob[:cut] if cut >= 0 else blob
    text = head.decode("ascii")
    root = _attrs(re.search(r"<VTKFile[^>]*>", text).group(0))
    order = "<" if root.get("byte_order", "LittleEndian") == "LittleEndian" else ">"
    header = root.get("header_type", "UInt32")
    raw = b""
    if cut >= 0:
        start = blob.index(b"_", cut) + 1
        raw = blob[start:blob.rindex(b"</AppendedData>")]
    piece = _attrs(re.search(r"<Piece[^>]*>", text).group(0))
    out = {"npoints": int(piece["NumberOfPoints"]),
           "ncells": int(piece["NumberOfCells"]), "arrays": {}}
    pos = 0
    section_at = []
    for m in re.finditer(r"<(Points|Cells|PointData|CellData|FieldData)\b", text):
        section_at.append((m.start(), m.group(1)))
    for m in re.finditer(r"<DataArray([^>]*?)(/?)>", text):
        a = _attrs(m.group(1))
        section = [s for at, s in section_at if at < m.start()][-1]
        comps = int(a.get("NumberOfComponents", "1"))
        if a.get("format") == "appended":
            values = _decode_appended(raw, int(a["offset"]), a["type"], order,
                                      header)
        else:
            end = text.index("</DataArray>", m.end())
            words = text[m.end():end].split()
            conv = float if a["type"].startswith("Float") else int
            values = [conv(w) for w in words]
        out["arrays"].setdefault(section, {})[a.get("Name", "")] = (comps, values)
        pos = m.end()
    return out
