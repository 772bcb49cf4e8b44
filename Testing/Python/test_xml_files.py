"""VTK XML files in every data mode read back whole with PointDetail's readers, on any expat.

Debian 12's current expat (2.5.0-1+deb12u5, like expat 2.6) defers reparsing, and VTK's own XML
readers then fail on every file in appended mode, the writers' default."""

import re

import numpy as np
import pointdetail
import pytest
from conftest import XML_MODES, assert_same_arrays
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersParallel import vtkExtractPolyDataPiece
from vtkmodules.vtkIOParallelXML import vtkXMLPPolyDataWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def named_array(values, name):
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    array.SetName(name)
    return array


@pytest.fixture(scope="module")
def mesh():
    """A 200 x 200 grid of triangles (40,000 points: several appended blocks) with arrays of
    every kind the pipeline writes."""
    rng = np.random.default_rng(12)
    n = 200
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    points = np.stack([x.ravel(), y.ravel(), rng.normal(0, 0.01, n * n)], axis=1)
    data = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points, deep=True))
    data.SetPoints(vtk_points)
    triangles = vtkCellArray()
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            triangles.InsertNextCell(3, [a, a + 1, a + n + 1])
            triangles.InsertNextCell(3, [a, a + n + 1, a + n])
    data.SetPolys(triangles)
    pd = data.GetPointData()
    pd.AddArray(named_array(rng.uniform(0, 1, (n * n, 2)), "UV"))
    pd.SetNormals(named_array(rng.normal(0, 1, (n * n, 3)).astype(np.float32), "Normals"))
    pd.AddArray(named_array(np.arange(n * n, dtype=np.int64), "OriginalIds"))
    pd.AddArray(named_array(rng.integers(0, 256, (n * n, 3)).astype(np.uint8), "RGB"))
    data.GetCellData().AddArray(named_array(rng.uniform(0, 1, triangles.GetNumberOfCells()), "Area"))
    return data


def read(reader_type, path):
    errors = []
    reader = reader_type()
    reader.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput(), errors


def assert_same(read_back, original):
    assert read_back.GetNumberOfPoints() == original.GetNumberOfPoints()
    assert read_back.GetNumberOfPolys() == original.GetNumberOfPolys()
    assert np.array_equal(vtk_to_numpy(read_back.GetPoints().GetData()),
                          vtk_to_numpy(original.GetPoints().GetData()))
    assert np.array_equal(vtk_to_numpy(read_back.GetPolys().GetConnectivityArray()),
                          vtk_to_numpy(original.GetPolys().GetConnectivityArray()))
    assert_same_arrays(read_back.GetPointData(), original.GetPointData(), "point")
    assert_same_arrays(read_back.GetCellData(), original.GetCellData(), "cell")


@pytest.mark.parametrize("mode", sorted(XML_MODES))
def test_vtp_in_every_data_mode_reads_back_whole(mesh, mode, tmp_path):
    path = tmp_path / "mesh.vtp"
    writer = vtkXMLPolyDataWriter()
    XML_MODES[mode](writer)
    writer.SetFileName(str(path))
    writer.SetInputData(mesh)
    assert writer.Write() == 1
    data, errors = read(pointdetail.vtkPointDetailXMLPolyDataReader, path)
    assert not errors
    assert_same(data, mesh)
    count = data.GetFieldData().GetArray("FilePointCount")
    assert count is not None and count.GetValue(0) == mesh.GetNumberOfPoints()


@pytest.mark.parametrize("mode", ["appended raw", "appended base64", "inline binary"])
def test_pvtp_pieces_in_every_data_mode_read_back_whole(mesh, mode, tmp_path):
    path = tmp_path / "mesh.pvtp"
    writer = vtkXMLPPolyDataWriter()
    XML_MODES[mode](writer)
    writer.SetNumberOfPieces(3)
    writer.SetStartPiece(0)
    writer.SetEndPiece(2)
    writer.SetFileName(str(path))
    pieces = vtkExtractPolyDataPiece()  # (the writer asks it for each piece in turn)
    pieces.SetInputData(mesh)
    writer.SetInputConnection(pieces.GetOutputPort())
    assert writer.Write() == 1
    assert len(list(tmp_path.glob("mesh_*.vtp"))) == 3
    data, errors = read(pointdetail.vtkPointDetailXMLPPolyDataReader, path)
    assert not errors
    # three pieces appended: the points of their borders repeated, every cell once
    assert data.GetNumberOfPolys() == mesh.GetNumberOfPolys()
    ids = vtk_to_numpy(data.GetPointData().GetArray("OriginalIds"))
    assert set(ids.tolist()) == set(range(mesh.GetNumberOfPoints()))
    original = vtk_to_numpy(mesh.GetPoints().GetData())
    kept = vtk_to_numpy(data.GetPoints().GetData())  # (the pieces' filter makes them float)
    assert np.array_equal(kept, original[ids].astype(kept.dtype))
    # a piece file's own count is not the whole's
    assert data.GetFieldData().GetArray("FilePointCount") is None


def test_the_file_count_stays_with_the_file_not_the_patch(bumpy_plane, tmp_path):
    """The selection's output is not the file: it drops the reader's FilePointCount, so that a
    patch selected again (or split over processes) is not checked against the file's size."""
    path = tmp_path / "mesh.vtp"
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(bumpy_plane[0])
    assert writer.Write() == 1
    reader = pointdetail.vtkPointDetailXMLPolyDataReader()
    reader.SetFileName(str(path))
    selection = pointdetail.vtkPointPatchSelection()
    selection.SetInputConnection(reader.GetOutputPort())
    selection.SetSeedPoint(0.5, 0.5, 0.0)
    selection.SetRadius(0.3)
    selection.Update()
    assert reader.GetOutput().GetFieldData().GetArray("FilePointCount") is not None
    assert selection.GetOutput().GetNumberOfPoints() > 1000
    assert selection.GetOutput().GetFieldData().GetArray("FilePointCount") is None


def test_the_build_switches_deferral_off_where_expat_has_it():
    # the configure-time check agrees with the expat.h the build used
    header = open("/usr/include/expat.h").read()
    declared = re.search(r"\bXML_SetReparseDeferralEnabled\s*\(", header) is not None
    assert pointdetail.vtkPointDetailXMLDataParser.CanDisableReparseDeferral() == declared


def test_a_truncated_file_fails_with_a_message(mesh, tmp_path):
    path = tmp_path / "mesh.vtp"
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(mesh)
    assert writer.Write() == 1
    contents = path.read_bytes()
    path.write_bytes(contents[: len(contents) // 2])
    data, errors = read(pointdetail.vtkPointDetailXMLPolyDataReader, path)
    assert errors
    assert data.GetNumberOfPoints() < mesh.GetNumberOfPoints()


def test_vtk_own_reader_fails_on_appended_files_where_expat_defers(mesh, tmp_path):
    """What the tests above guard against: where the expat declares the switch it defers
    reparsing, and VTK's own reader then reads nothing of an appended file."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    path = tmp_path / "mesh.vtp"
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(mesh)
    assert writer.Write() == 1
    data, errors = read(vtkXMLPolyDataReader, path)
    deferring = pointdetail.vtkPointDetailXMLDataParser.CanDisableReparseDeferral()
    assert (data.GetNumberOfPoints() == 0) == deferring


def read_saying(reader_type, path):
    """The reader's output and the error messages it said."""
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    messages = []

    @calldata_type(VTK_STRING)
    def said(caller, event, message):
        messages.append(message)

    reader = reader_type()
    reader.AddObserver(vtkCommand.ErrorEvent, said)
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput(), " ".join(messages)


def write_vtp(data, path, mode):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(data)
    XML_MODES[mode](writer)
    assert writer.Write() == 1
    return path.read_bytes()


# a compressed array's block header: [blocks, block size, last block size, stored sizes...];
# VTK allocates a block of the declared size before it reads a byte of it
# (the word of the header to change, its new value (2^31 or 2^40 in 64-bit headers, when
# None), and what the refusal says)
LYING_BLOCK_HEADERS = {
    "a block of two gigabytes": (1, None, "more than compression can give"),
    "two billion blocks": (0, None, "blocks, more than the file holds"),
    "a block stored in two gigabytes": (3, None, "beyond the end of the file"),
    "no blocks, a last one of 40 bytes": (0, "no blocks", "declares blocks of"),
}


@pytest.mark.parametrize("lie", LYING_BLOCK_HEADERS)
def test_a_compressed_block_header_that_lies_is_refused_appended(mesh, lie, tmp_path):
    import struct
    contents = bytearray(write_vtp(mesh, tmp_path / "mesh.vtp", "appended raw"))
    word = 8 if b'header_type="UInt64"' in contents else 4
    data = contents.index(b"_", contents.index(b"<AppendedData")) + 1
    element = re.search(rb'<DataArray[^>]*Name="Points"[^>]*>', bytes(contents)).group(0)
    header = data + int(re.search(rb'offset="(\d+)"', element).group(1))
    which, value, message = LYING_BLOCK_HEADERS[lie]
    if value == "no blocks":  # (VTK then reads a last block it has no stored size for)
        struct.pack_into("<Q" if word == 8 else "<I", contents, header + 2 * word, 40)
        value = 0
    value = 1 << (40 if word == 8 else 31) if value is None else value
    assert struct.unpack_from("<Q" if word == 8 else "<I", contents, header)[0] > 1  # several blocks
    struct.pack_into("<Q" if word == 8 else "<I", contents, header + which * word, value)
    (tmp_path / "lying.vtp").write_bytes(bytes(contents))
    read_back, said = read_saying(pointdetail.vtkPointDetailXMLPolyDataReader, tmp_path / "lying.vtp")
    assert read_back.GetNumberOfPoints() == 0
    assert message in said and "'Points'" in said, said


def test_a_compressed_block_header_that_lies_is_refused_inline(mesh, tmp_path):
    import base64
    import struct
    contents = write_vtp(mesh, tmp_path / "mesh.vtp", "inline binary").decode("ascii")
    word = 8 if 'header_type="UInt64"' in contents else 4
    element = re.search(r'<DataArray[^>]*Name="Points"[^>]*>\s*', contents)
    start = element.end()
    blocks = struct.unpack_from("<Q" if word == 8 else "<I", base64.b64decode(contents[start:start + 4 * word]))[0]
    length = 4 * -(-(3 + blocks) * word // 3)  # the header's own base64, padded
    header = bytearray(base64.b64decode(contents[start:start + length]))
    struct.pack_into("<Q" if word == 8 else "<I", header, word, 1 << (40 if word == 8 else 31))  # block size
    lying = contents[:start] + base64.b64encode(bytes(header)).decode("ascii") + contents[start + length:]
    (tmp_path / "lying.vtp").write_text(lying)
    read_back, said = read_saying(pointdetail.vtkPointDetailXMLPolyDataReader, tmp_path / "lying.vtp")
    assert read_back.GetNumberOfPoints() == 0
    assert "more than compression can give" in said, said
    # and the file as written reads
    read_back, said = read_saying(pointdetail.vtkPointDetailXMLPolyDataReader, tmp_path / "mesh.vtp")
    assert read_back.GetNumberOfPoints() == mesh.GetNumberOfPoints() and not said


def write_pieces(mesh, folder, pieces=2):
    writer = vtkXMLPPolyDataWriter()
    writer.SetFileName(str(folder / "mesh.pvtp"))
    writer.SetInputData(mesh)
    writer.SetNumberOfPieces(pieces)
    writer.SetStartPiece(0)
    writer.SetEndPiece(pieces - 1)
    writer.SetDataModeToAscii()
    assert writer.Write() == 1
    return folder / "mesh.pvtp"


def test_a_piece_unlike_its_summary_is_refused_not_copied_past_the_end(mesh, tmp_path):
    # VTK copies the piece's 3-component normals as the summary's 6: past the end of the output
    summary = write_pieces(mesh, tmp_path)
    text = summary.read_text()
    lying = re.sub(r'(<PDataArray[^>]*Name="Normals"[^>]*NumberOfComponents=")3"', r'\g<1>6"', text)
    assert lying != text
    summary.write_text(lying)
    read_back, said = read_saying(pointdetail.vtkPointDetailXMLPPolyDataReader, summary)
    assert "the summary file declares 6" in said, said
    assert read_back.GetNumberOfPoints() == 0
    assert read_back.GetFieldData().GetArray("PieceNotRead") is not None


def test_a_piece_that_cannot_be_read_marks_the_output(mesh, tmp_path):
    # VTK's reader leaves such a piece out and says nothing more: a run would go on without it
    summary = write_pieces(mesh, tmp_path)
    (tmp_path / "mesh" / "mesh_1.vtp").unlink() if (tmp_path / "mesh").is_dir() else (tmp_path / "mesh_1.vtp").unlink()
    read_back, said = read_saying(pointdetail.vtkPointDetailXMLPPolyDataReader, summary)
    assert "cannot read piece 1" in said, said
    assert read_back.GetNumberOfPoints() == 0
    assert read_back.GetFieldData().GetArray("PieceNotRead").GetValue(0) == 1
    # a PointDetail filter refuses such an input instead of running on nothing
    select = pointdetail.vtkPointPatchSelection()
    select.SetController(None)
    select.SetInputData(read_back)
    refusals = []  # (an observer: GlobalWarningDisplayOff would silence every later test too)
    select.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: refusals.append(event))
    select.Update()
    assert refusals
    assert select.GetOutput().GetNumberOfPoints() == 0


def test_a_fifo_is_refused_not_read_forever(tmp_path):
    # a piece file a summary names may be a FIFO (or /dev/stdin): reading it would never end
    import os
    fifo = tmp_path / "piece.vtp"
    os.mkfifo(fifo)
    data, said = read_saying(pointdetail.vtkPointDetailXMLPolyDataReader, fifo)
    assert "is not a regular file" in said, said
    assert data.GetNumberOfPoints() == 0


def test_lzma_compresses_past_zlib_and_reads(tmp_path):
    # a large LZMA block of zeros shrinks more than zlib's best (1032:1): the bound is LZMA's own
    count = 1 << 21
    data = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.zeros((count, 3)), deep=True))
    data.SetPoints(points)
    data.GetPointData().AddArray(named_array(np.zeros(count), "Zeros"))
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(tmp_path / "zeros.vtp"))
    writer.SetInputData(data)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.SetCompressorTypeToLZMA()
    writer.SetBlockSize(1 << 22)
    assert writer.Write() == 1
    stored = (tmp_path / "zeros.vtp").stat().st_size
    assert count * 8 > 1032 * stored  # (what the test is about: beyond zlib's ratio)
    read_back, said = read_saying(pointdetail.vtkPointDetailXMLPolyDataReader, tmp_path / "zeros.vtp")
    assert read_back.GetNumberOfPoints() == count and not said, said
