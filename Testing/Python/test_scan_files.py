"""vtkScanReader and vtkScanWriter from Python: the bunny in three scanner formats, a PTX written
by an independent script, LAS records kept through a write, bad files refused."""

import os

import numpy as np
import pointdetail
import pytest
import scan_fixtures
from conftest import array_of, points_of, shared_data
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOPLY import vtkPLYWriter


def scan_file(name):
    return shared_data(os.path.join("scans", name))


def read(path, columns=None):
    reader = pointdetail.vtkScanReader()
    reader.SetFileName(path)
    if columns:
        reader.SetColumns(columns)
    reader.Update()
    return reader.GetOutput()


def failing_read(path):
    reader = pointdetail.vtkScanReader()
    messages = []

    def collect(caller, event, calldata=None):
        messages.append(calldata)

    collect.CallDataType = VTK_STRING  # the message reaches the observer
    reader.AddObserver(vtkCommand.ErrorEvent, collect)
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, collect)
    reader.SetFileName(path)
    ok = reader.GetExecutive().Update()
    return ok, " ".join(m for m in messages if m), reader.GetOutput()


def expected_bunny():
    table = np.loadtxt(scan_file("bunny-expected.csv"), delimiter=",", skiprows=1)
    return table[:, :3], table[:, 3:6], table[:, 6], table[:, 7]


def test_the_bunny_as_las_has_every_field():
    data = read(scan_file("bunny.las"))
    xyz, rgb, intensity, classes = expected_bunny()
    assert data.GetNumberOfPoints() == len(xyz) == data.GetNumberOfVerts()
    assert data.GetPoints().GetDataType() == 11  # VTK_DOUBLE
    assert np.abs(points_of(data) - xyz).max() <= 0.5e-6 + 1e-12
    colors = data.GetPointData().GetScalars()
    assert colors.GetName() == "Colors" and colors.GetDataTypeAsString() == "unsigned char"
    assert np.array_equal(vtk_to_numpy(colors), rgb)
    assert np.array_equal(array_of(data, "Intensity"), intensity)
    assert np.array_equal(array_of(data, "Classification"), classes)
    assert np.all(array_of(data, "ReturnNumber") == 1)
    assert data.GetFieldData().GetArray("LASHeader").GetNumberOfTuples() == 227


def test_the_bunny_as_pcd_and_pts():
    xyz, rgb, intensity, _ = expected_bunny()
    pcd = read(scan_file("bunny.pcd"))
    assert np.abs(points_of(pcd) - xyz).max() < 1e-7
    assert np.array_equal(array_of(pcd, "Colors"), rgb)
    pts = read(scan_file("bunny.pts"))
    assert np.abs(points_of(pts) - xyz).max() <= 5e-7 + 1e-12
    assert np.array_equal(array_of(pts, "Intensity"), intensity - 2048)
    assert np.array_equal(array_of(pts, "Colors"), rgb)


def test_a_ptx_from_an_independent_writer(tmp_path):
    path = str(tmp_path / "two-scans.ptx")
    xyz, intensity, rgb, scan = scan_fixtures.write_ptx(path)
    data = read(path)
    assert data.GetNumberOfPoints() == len(xyz)
    assert np.abs(points_of(data) - xyz).max() < 1e-9
    assert np.allclose(array_of(data, "Intensity"), intensity, atol=1e-7)
    assert np.array_equal(array_of(data, "Colors"), rgb)
    assert np.array_equal(array_of(data, "ScanIndex"), scan)


def test_las_records_survive_a_write_of_an_edit(tmp_path):
    source = scan_file("bunny.las")
    data = read(source)
    points = vtk_to_numpy(data.GetPoints().GetData())
    moved = points[:, 0] > np.median(points[:, 0])
    points[moved, 2] += 0.001
    data.GetPoints().Modified()
    writer = pointdetail.vtkScanWriter()
    writer.SetInputData(data)
    writer.SetFileName(str(tmp_path / "edited.las"))
    assert writer.Write() == 1
    before = np.fromfile(source, dtype=np.uint8)
    after = np.fromfile(str(tmp_path / "edited.las"), dtype=np.uint8)
    assert len(before) == len(after)
    records_before = before[227:].reshape(-1, 26)
    records_after = after[227:].reshape(-1, 26)
    assert np.array_equal(records_before[:, 8:12][~moved], records_after[:, 8:12][~moved])
    assert not np.any(np.all(records_before[:, 8:12][moved] == records_after[:, 8:12][moved], axis=1))
    assert np.array_equal(records_before[:, :8], records_after[:, :8])
    assert np.array_equal(records_before[:, 12:], records_after[:, 12:]), "fields other than z changed"


@pytest.mark.parametrize("extension", ["las", "e57", "pcd", "pts", "ptx", "xyz", "csv"])
def test_every_format_round_trips_through_the_writer(tmp_path, extension):
    data = read(scan_file("bunny.las"))
    path = str(tmp_path / f"bunny.{extension}")
    writer = pointdetail.vtkScanWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    assert writer.Write() == 1
    back = read(path)
    assert back.GetNumberOfPoints() == data.GetNumberOfPoints()
    tolerance = 1e-7 if extension == "pcd" else 1e-12
    assert np.abs(points_of(back) - points_of(data)).max() <= tolerance
    assert np.array_equal(array_of(back, "Colors"), array_of(data, "Colors"))
    if extension != "ptx":
        assert np.array_equal(array_of(back, "Intensity"), array_of(data, "Intensity"))
    if extension in ("las", "e57", "pcd", "xyz", "csv"):
        assert np.array_equal(array_of(back, "Classification"), array_of(data, "Classification"))
        assert np.array_equal(array_of(back, "PointSourceId"), array_of(data, "PointSourceId"))


def test_bad_files_fail_the_update_with_a_message(tmp_path):
    ok, message, _ = failing_read(str(tmp_path / "missing.las"))
    assert ok == 0 and "missing.las" in message and "cannot open" in message
    laz = tmp_path / "scan.laz"
    laz.write_bytes(b"LASF" + bytes(300))
    ok, message, _ = failing_read(str(laz))
    assert ok == 0 and "laszip" in message
    cut = tmp_path / "cut.las"
    cut.write_bytes(open(scan_file("bunny.las"), "rb").read()[:5000])
    ok, message, _ = failing_read(str(cut))
    assert ok == 0 and "truncated" in message and "cut.las" in message
    odd = tmp_path / "scan.e58"
    odd.write_text("1 2 3\n")
    ok, message, _ = failing_read(str(odd))
    assert ok == 0 and "extension" in message


def test_an_e57_from_an_independent_writer(tmp_path):
    path = str(tmp_path / "two-stations.e57")
    xyz, intensity, rgb, scan = scan_fixtures.write_e57(path)
    data = read(path)
    assert data.GetNumberOfPoints() == len(xyz), "the invalid points are left out"
    assert np.abs(points_of(data) - xyz).max() < 1e-9
    assert np.allclose(array_of(data, "Intensity"), intensity, atol=1e-6)
    assert np.array_equal(array_of(data, "Colors"), rgb)
    assert np.array_equal(array_of(data, "ScanIndex"), scan)


def test_an_e57_written_back_keeps_its_stations(tmp_path):
    path = str(tmp_path / "two-stations.e57")
    scan_fixtures.write_e57(path)
    data = read(path)
    writer = pointdetail.vtkScanWriter()
    writer.SetInputData(data)
    writer.SetFileName(str(tmp_path / "back.e57"))
    assert writer.Write() == 1
    back = read(str(tmp_path / "back.e57"))
    assert np.abs(points_of(back) - points_of(data)).max() < 1e-9
    for name in ("Intensity", "Colors", "ScanIndex"):
        assert np.array_equal(array_of(back, name), array_of(data, name)), name


def test_a_damaged_e57_page_is_refused(tmp_path):
    path = tmp_path / "damaged.e57"
    scan_fixtures.write_e57(str(path))
    data = bytearray(path.read_bytes())
    data[1500] ^= 0x10
    path.write_bytes(bytes(data))
    ok, message, _ = failing_read(str(path))
    assert ok == 0 and "checksum of page 1" in message and "damaged.e57" in message


def test_obj_and_off_meshes_read_as_vtk_reads_them(tmp_path):
    # spot.obj by this reader and by VTK's: the same vertices and faces; then the same mesh as
    # an OFF file written here, read back alike
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    path = shared_data("spot.obj")
    mine = read(path)
    theirs = vtkOBJReader()
    theirs.SetFileName(path)
    theirs.Update()
    vtk_mesh = theirs.GetOutput()
    assert mine.GetNumberOfPolys() == vtk_mesh.GetNumberOfPolys() > 1000
    assert mine.GetPointData().GetTCoords() is not None  # (spot has texture coordinates)
    # (VTK's reader splits vertices whose corners differ: compare faces' corner positions)
    def corners(mesh):
        points = points_of(mesh)
        cells = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray())
        return points[cells]
    assert np.abs(corners(mine) - corners(vtk_mesh)).max() < 1e-6
    points = points_of(mine)
    faces = vtk_to_numpy(mine.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    off = tmp_path / "spot.off"
    with open(off, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        out.writelines("%.17g %.17g %.17g\n" % tuple(p) for p in points)
        out.writelines("3 %d %d %d\n" % tuple(f) for f in faces)
    again = read(str(off))
    assert np.array_equal(points_of(again), points)
    assert np.array_equal(vtk_to_numpy(again.GetPolys().GetConnectivityArray()).reshape(-1, 3), faces)


def read_piece(path, piece, pieces):
    reader = pointdetail.vtkScanReader()
    reader.SetFileName(str(path))
    reader.UpdatePiece(piece, pieces, 0)
    return reader.GetOutput()


@pytest.mark.parametrize("pieces", [2, 3, 7])
def test_a_las_and_a_binary_ply_cloud_are_read_a_piece_per_process(tmp_path, pieces):
    # piece k of N: the k-th of N runs of the file's points, in order, with every field; the runs
    # together are the file, and each records how many points the file has
    las = scan_file("bunny.las")
    whole = read(las)
    ply = tmp_path / "bunny.ply"
    bare = vtkPolyData()  # (the bunny's points as a binary PLY, by VTK's writer)
    bare.SetPoints(whole.GetPoints())
    writer = vtkPLYWriter()
    writer.SetInputData(bare)
    writer.SetFileName(str(ply))
    writer.SetFileTypeToBinary()
    assert writer.Write() == 1
    for path, fields in ((las, ("Intensity", "Classification", "Colors")), (ply, ())):
        parts = [read_piece(path, k, pieces) for k in range(pieces)]
        sizes = [p.GetNumberOfPoints() for p in parts]
        n = whole.GetNumberOfPoints()
        assert sum(sizes) == n and max(sizes) - min(sizes) <= 1, (path, sizes)
        assert all(p.GetFieldData().GetArray("FilePointCount").GetValue(0) == n for p in parts)
        assert all(p.GetNumberOfVerts() == p.GetNumberOfPoints() for p in parts)
        assert np.array_equal(np.concatenate([points_of(p) for p in parts]), points_of(read(str(path))))
        for name in fields:
            assert np.array_equal(np.concatenate([array_of(p, name) for p in parts]), array_of(whole, name)), name


def test_the_other_formats_are_read_whole_by_the_first_piece(tmp_path):
    # an E57 (or a text file, a mesh) has no records of one size: piece 0 reads it all
    e57 = tmp_path / "bunny.e57"
    writer = pointdetail.vtkScanWriter()
    writer.SetInputData(read(scan_file("bunny.las")))
    writer.SetFileName(str(e57))
    assert writer.Write() == 1
    first, second = read_piece(e57, 0, 2), read_piece(e57, 1, 2)
    assert first.GetNumberOfPoints() == read(str(e57)).GetNumberOfPoints() > 0
    assert second.GetNumberOfPoints() == 0
