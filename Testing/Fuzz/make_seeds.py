#!/usr/bin/python3
"""Writes the fuzz targets' seed inputs (seeds/<corpus>/): small valid files of every variant a
reader knows, for libFuzzer to mutate. They are in the repository; run this again only to change
them. Uses ParaView's vtkmodules (Debian's /usr/bin/python3) for the binary VTP variants.

    Testing/Fuzz/make_seeds.py
"""
import os
import struct
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "Python"))
import scan_fixtures  # noqa: E402 (the independent PTX and E57 writers of the reader tests)

# a unit square of two triangles, lifted a little at one corner
POINTS = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.25), (0.0, 1.0, 0.0)]
NORMALS = [(0.0, 0.0, 1.0)] * 4
COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)]
FACES = [(0, 1, 2), (0, 2, 3)]


def write(corpus, name, contents):
    folder = os.path.join(HERE, "seeds", corpus)
    os.makedirs(folder, exist_ok=True)
    mode = "wb" if isinstance(contents, bytes) else "w"
    with open(os.path.join(folder, name), mode) as file:
        file.write(contents)


def ply_seeds():
    header = ["ply", None, "element vertex 4", "property float x", "property float y",
              "property float z", "property float nx", "property float ny", "property float nz",
              "property uchar red", "property uchar green", "property uchar blue",
              "element face 2", "property list uchar int vertex_indices", "end_header"]
    header[1] = "format ascii 1.0"
    rows = [" ".join(map(str, p + n + c)) for p, n, c in zip(POINTS, NORMALS, COLOURS)]
    rows += ["3 " + " ".join(map(str, f)) for f in FACES]
    write("ply", "square-ascii.ply", "\n".join(header + rows) + "\n")
    for name, order, tag in (("little", "<", "binary_little_endian"),
                             ("big", ">", "binary_big_endian")):
        header[1] = "format %s 1.0" % tag
        body = b"".join(struct.pack(order + "6f3B", *(p + n + c))
                        for p, n, c in zip(POINTS, NORMALS, COLOURS))
        body += b"".join(struct.pack(order + "B3i", 3, *f) for f in FACES)
        write("ply", "square-%s.ply" % name, ("\n".join(header) + "\n").encode() + body)
    write("ply", "points-only.ply", "ply\nformat ascii 1.0\ncomment a cloud\nelement vertex 3\n"
          "property double x\nproperty double y\nproperty double z\nend_header\n"
          "0 0 0\n1 0 0\n0 1 0\n")


def text_seeds():
    obj = ["# a square", "mtllib none.mtl"] + ["v %g %g %g" % p for p in POINTS]
    obj += ["vn 0 0 1", "vt 0 0", "vt 1 0", "vt 1 1", "vt 0 1"]
    obj += ["f 1/1/1 2/2/1 3/3/1", "f 1//1 3//1 4//1", "l 1 2 3"]
    write("obj", "square.obj", "\n".join(obj) + "\n")
    write("obj", "negative-indices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n")
    write("obj", "cloud.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")
    off = ["OFF", "4 2 0"] + ["%g %g %g" % p for p in POINTS] + ["3 %d %d %d" % f for f in FACES]
    write("off", "square.off", "\n".join(off) + "\n")
    noff = ["CNOFF", "# normals and colours", "4 2 0"]
    noff += ["%g %g %g %g %g %g %d %d %d 255" % (p + n + c) for p, n, c in zip(POINTS, NORMALS, COLOURS)]
    noff += ["3 %d %d %d" % f for f in FACES]
    write("off", "square-normals-colours.off", "\n".join(noff) + "\n")
    write("xyz", "cloud.xyz", "# x y z\n" + "".join("%g %g %g\n" % p for p in POINTS))
    write("xyz", "cloud-normals.xyz", "".join("%g %g %g %g %g %g\n" % (p + n)
                                                for p, n in zip(POINTS, NORMALS)))


def square_polydata():
    data = vtkPolyData()
    points = vtkPoints()
    for p in POINTS:
        points.InsertNextPoint(p)
    data.SetPoints(points)
    polys = vtkCellArray()
    for f in FACES:
        polys.InsertNextCell(3, f)
    data.SetPolys(polys)
    normals = vtkFloatArray()
    normals.SetName("Normals")
    normals.SetNumberOfComponents(3)
    for n in NORMALS:
        normals.InsertNextTuple(n)
    data.GetPointData().SetNormals(normals)
    return data


def lattice_polydata():
    """A 4 x 4 lattice over [0,1]^2 that also carries each control point's UV and Detail: a file
    vtkGeometricDetailMapping takes as both its inputs."""
    data = vtkPolyData()
    points = vtkPoints()
    uv = vtkDoubleArray()
    uv.SetName("UV")
    uv.SetNumberOfComponents(2)
    detail = vtkDoubleArray()
    detail.SetName("Detail")
    detail.SetNumberOfComponents(3)
    for j in range(4):
        for i in range(4):
            points.InsertNextPoint(i / 3.0, j / 3.0, 0.1 * i * j)
            uv.InsertNextTuple2(i / 3.0, j / 3.0)
            detail.InsertNextTuple3(0.0, 0.0, 0.01 * (i - j))
    data.SetPoints(points)
    data.GetPointData().AddArray(uv)
    data.GetPointData().AddArray(detail)
    dims = vtkIntArray()
    dims.SetName("LatticeDimensions")
    dims.InsertNextValue(4)
    dims.InsertNextValue(4)
    bounds = vtkDoubleArray()
    bounds.SetName("ParameterBounds")
    for value in (0.0, 1.0, 0.0, 1.0):
        bounds.InsertNextValue(value)
    data.GetFieldData().AddArray(dims)
    data.GetFieldData().AddArray(bounds)
    return data


def vtp_seeds(corpus, data, stem):
    """The writer's variants: ascii; inline binary plain, zlib, lz4 and lzma; appended raw, raw
    zlib (also with 64-bit headers, big endian) and base64 zlib."""
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.WriteToOutputStringOn()
    variants = [("ascii", writer.SetDataModeToAscii, None, False),
                ("binary", writer.SetDataModeToBinary, None, False),
                ("binary-zlib", writer.SetDataModeToBinary, writer.SetCompressorTypeToZLib, False),
                ("binary-lz4", writer.SetDataModeToBinary, writer.SetCompressorTypeToLZ4, False),
                ("appended", writer.SetDataModeToAppended, None, False),
                ("zlib", writer.SetDataModeToAppended, writer.SetCompressorTypeToZLib, False),
                ("appended-base64-zlib", writer.SetDataModeToAppended, writer.SetCompressorTypeToZLib, True),
                ("binary-lzma", writer.SetDataModeToBinary, writer.SetCompressorTypeToLZMA, False),
                ("appended-zlib-uint64-big-endian", writer.SetDataModeToAppended, writer.SetCompressorTypeToZLib,
                 False)]
    for name, mode, compressor, encoded in variants:
        mode()
        (compressor or writer.SetCompressorTypeToNone)()
        writer.SetEncodeAppendedData(encoded)
        wide = name.endswith("uint64-big-endian")
        writer.SetHeaderTypeToUInt64() if wide else writer.SetHeaderTypeToUInt32()
        writer.SetByteOrderToBigEndian() if wide else writer.SetByteOrderToLittleEndian()
        writer.Write()
        text = writer.GetOutputString()  # str for ascii, bytes for the binary modes
        write(corpus, "%s-%s.vtp" % (stem, name), text if isinstance(text, bytes) else text.encode())


def pvtp_seeds():
    summary = """<?xml version="1.0"?>
<VTKFile type="PPolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <PPolyData GhostLevel="0">
    <PPointData Normals="Normals">
      <PDataArray type="Float32" Name="Normals" NumberOfComponents="3"/>
    </PPointData>
    <PPoints>
      <PDataArray type="Float32" Name="Points" NumberOfComponents="3"/>
    </PPoints>
%s  </PPolyData>
</VTKFile>
"""
    write("pvtp", "one-piece.pvtp", summary % '    <Piece Source="piece0.vtp"/>\n')
    write("pvtp", "two-pieces.pvtp", summary % ('    <Piece Source="piece0.vtp"/>\n' * 2))


def las_file(minor, point_format, record_length, records, vlrs=b"", vlr_count=0, evlrs=b"", evlr_count=0):
    """A LAS file laid out from the specification's header table around the given records."""
    header_size = {2: 227, 3: 235, 4: 375}[minor]
    header = bytearray(header_size)
    header[0:4] = b"LASF"
    header[24], header[25] = 1, minor
    struct.pack_into("<HIIBHI", header, 94, header_size, header_size + len(vlrs), vlr_count,
                     point_format, record_length, len(records) if point_format < 6 else 0)
    struct.pack_into("<3d3d", header, 131, 0.01, 0.01, 0.01, 100.0, 200.0, 0.0)
    struct.pack_into("<6d", header, 179, 1.0, 0.0, 1.0, 0.0, 0.25, 0.0)
    body = b"".join(records)
    if minor == 4:
        evlr_start = header_size + len(vlrs) + len(body) if evlr_count else 0
        struct.pack_into("<QIQ", header, 235, evlr_start, evlr_count, len(records))
    return bytes(header) + vlrs + body + evlrs


def las_seeds():
    legacy = []
    for k, (x, y, z) in enumerate(POINTS):
        r, g, b = COLOURS[k]
        legacy.append(struct.pack("<3iHBBbBHd3H", int(x * 100), int(y * 100), int(z * 100), 100 * k, 0x09,
                                  k, -5, 0, 7, 1000.5 + k, r * 257, g * 257, b * 257))
    write("las", "square-format3.las", las_file(2, 3, 34, legacy))
    descriptor = bytearray(192)
    descriptor[2] = 4  # int16
    descriptor[4:10] = b"Height"
    vlr = bytearray(54)
    vlr[2:11] = b"LASF_Spec"
    struct.pack_into("<HH", vlr, 18, 4, 192)
    evlr = bytearray(60)
    evlr[2:6] = b"user"
    struct.pack_into("<HQ", evlr, 18, 1, 3)
    extended = []
    for k, (x, y, z) in enumerate(POINTS):
        r, g, b = COLOURS[k]
        extended.append(struct.pack("<3iHBBBBhHd3Hh", int(x * 100), int(y * 100), int(z * 100), 100 * k,
                                    0x11, 0x20, 40 + k, 0, -300, 7, 1000.5 + k, r * 257, g * 257, b * 257, -k))
    write("las", "square-format7-extra-bytes.las",
          las_file(4, 7, 38, extended, bytes(vlr) + bytes(descriptor), 1, bytes(evlr) + b"abc", 1))


def pcd_seeds():
    header = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb normal_x normal_y normal_z intensity\n"
              "SIZE 4 4 4 4 4 4 4 2\nTYPE F F F U F F F U\nCOUNT 1 1 1 1 1 1 1 1\nWIDTH 4\nHEIGHT 1\n"
              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA %s\n")
    rows = [(p, (c[0] << 16) | (c[1] << 8) | c[2], n, 10 * k)
            for k, (p, n, c) in enumerate(zip(POINTS, NORMALS, COLOURS))]
    write("pcd", "square-ascii.pcd", header % "ascii" + "".join(
        "%g %g %g %d %g %g %g %d\n" % (p + (rgb,) + n + (i,)) for p, rgb, n, i in rows))
    write("pcd", "square-binary.pcd", (header % "binary").encode() + b"".join(
        struct.pack("<3fI3fH", *(p + (rgb,) + n + (i,))) for p, rgb, n, i in rows))
    # binary_compressed: the fields one after another, as LZF literal runs (a control byte
    # giving the run's length - 1, at most 32 bytes a run)
    columns = b"".join(struct.pack("<4f", *(p[a] for p, _, _, _ in rows)) for a in range(3))
    columns += struct.pack("<4I", *(rgb for _, rgb, _, _ in rows))
    columns += b"".join(struct.pack("<4f", *(n[a] for _, _, n, _ in rows)) for a in range(3))
    columns += struct.pack("<4H", *(i for _, _, _, i in rows))
    packed = b"".join(bytes([len(columns[k:k + 32]) - 1]) + columns[k:k + 32] for k in range(0, len(columns), 32))
    write("pcd", "square-compressed.pcd", (header % "binary_compressed").encode() +
          struct.pack("<II", len(packed), len(columns)) + packed)


def scan_text_seeds():
    write("pts", "square.pts", "4\n" + "".join("%g %g %g %d %d %d %d\n" % (p + (k - 2,) + c)
                                              for k, (p, c) in enumerate(zip(POINTS, COLOURS))))
    write("csv", "square.csv", "//X,Y,Z,R,G,B,Intensity,Classification\n" + "".join(
        "%g,%g,%g,%d,%d,%d,%g,%d\n" % (p + c + (0.5 * k, k)) for k, (p, c) in enumerate(zip(POINTS, COLOURS))))
    with tempfile.TemporaryDirectory() as folder:
        for corpus, writer in (("ptx", scan_fixtures.write_ptx), ("e57", scan_fixtures.write_e57)):
            path = os.path.join(folder, "seed." + corpus)
            writer(path)
            with open(path, "rb") as file:
                write(corpus, "two-scans." + corpus, file.read())


if __name__ == "__main__":
    ply_seeds()
    text_seeds()
    # vtkScanReader's PLY, OBJ and OFF corpora start as the point set files' do
    for corpus in ("ply", "obj", "off"):
        for name in sorted(os.listdir(os.path.join(HERE, "seeds", corpus))):
            with open(os.path.join(HERE, "seeds", corpus, name), "rb") as file:
                write(corpus + "bulk", name, file.read())
    vtp_seeds("vtp", square_polydata(), "square")
    vtp_seeds("stage", lattice_polydata(), "lattice")
    pvtp_seeds()
    las_seeds()
    pcd_seeds()
    scan_text_seeds()
