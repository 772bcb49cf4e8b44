#!/usr/bin/python3
"""Writes the fuzz targets' seed inputs (seeds/<corpus>/): small valid files of every variant a
reader knows, for libFuzzer to mutate. They are in the repository; run this again only to change
them. Uses ParaView's vtkmodules (Debian's /usr/bin/python3) for the binary VTP variants.

    Testing/Fuzz/make_seeds.py
"""
import os
import struct

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))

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


if __name__ == "__main__":
    ply_seeds()
    text_seeds()
    vtp_seeds("vtp", square_polydata(), "square")
    vtp_seeds("stage", lattice_polydata(), "lattice")
    pvtp_seeds()
