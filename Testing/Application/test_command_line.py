"""The pointdetail command-line tool: the main job on the default model, the stage subcommands
chained on files, and clear failures on bad input."""

import os
import subprocess
import sys

import numpy as np
import pointdetail
from vtkmodules.util.numpy_support import vtk_to_numpy

TOOL = os.environ["POINTDETAIL_TOOL"]
DATA = os.environ["POINTDETAIL_SHARED_DATA_DIR"]


def run(*arguments, expect=0, environment=None):
    result = subprocess.run([TOOL, *arguments], capture_output=True, text=True, timeout=600,
                            env=None if environment is None else dict(os.environ, **environment))
    assert result.returncode == expect, (arguments, result.returncode, result.stdout, result.stderr)
    return result


def read(path):
    reader = pointdetail.vtkPointDetailXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)


def test_main_job_writes_results_renderings_and_timings(tmp_path):
    result = run("run", "--output", str(tmp_path), "--image-size", "200")
    for name in ["patch.vtp", "lattice.vtp", "detail.vtp", "edited-model.ply", "transferred.ply",
                 "1-model-and-patch.png", "6-transferred.png", "timings.txt"]:
        assert (tmp_path / name).stat().st_size > 0, name
    assert "select patch" in result.stdout and "total" in result.stdout
    assert "%" in result.stderr  # progress of the long stages
    # the edit moved the patch and nothing else
    patch = read(tmp_path / "patch.vtp")
    edited = read(tmp_path / "edited-patch.vtp")
    moved = np.linalg.norm(points(edited) - points(patch), axis=1)
    assert moved.max() > 0


def detail_of_spot(tmp_path, levels):
    """select, parameterize, fit and extract on spot.obj: patch.vtp, lattice.vtp, detail.vtp"""
    model = os.path.join(DATA, "spot.obj")
    run("select", "--input", model, "--output", str(tmp_path / "patch.vtp"),
        "--seed", "0,0,0", "--radius", "0.4", "--quiet")
    run("parameterize", "--input", str(tmp_path / "patch.vtp"), "--output", str(tmp_path / "uv.vtp"), "--quiet")
    run("fit", "--input", str(tmp_path / "uv.vtp"), "--lattice", str(tmp_path / "lattice.vtp"),
        "--levels", str(levels), "--quiet")
    run("extract", "--input", str(tmp_path / "uv.vtp"), "--lattice", str(tmp_path / "lattice.vtp"),
        "--output", str(tmp_path / "detail.vtp"), "--quiet")


def test_stages_chain_on_files_and_round_trip(tmp_path):
    detail_of_spot(tmp_path, 3)
    # the patch's detail transferred onto itself, blended across a belt into its own: unchanged
    run("transfer", "--source", str(tmp_path / "uv.vtp"), "--target", str(tmp_path / "uv.vtp"),
        "--output", str(tmp_path / "self.vtp"), "--lattice", str(tmp_path / "self-lattice.vtp"), "--belt", "--quiet")
    transferred = read(tmp_path / "self.vtp")
    assert transferred.GetFieldData().GetArray("DetailScale").GetValue(0) == 1.0
    assert (tmp_path / "self-lattice.vtp").stat().st_size > 0
    run("mix", "--target", str(tmp_path / "uv.vtp"), "--first", str(tmp_path / "uv.vtp"),
        "--second", str(tmp_path / "uv.vtp"), "--weight", "0.3", "--output", str(tmp_path / "mixed.vtp"), "--quiet")
    mixed = points(read(tmp_path / "mixed.vtp"))
    patch = points(read(tmp_path / "patch.vtp"))
    assert np.abs(mixed - patch).max() < 1e-6 * np.linalg.norm(patch.max(axis=0) - patch.min(axis=0))
    run("map", "--input", str(tmp_path / "detail.vtp"), "--lattice", str(tmp_path / "lattice.vtp"),
        "--output", str(tmp_path / "mapped.vtp"), "--quiet")
    patch = points(read(tmp_path / "patch.vtp"))
    mapped = points(read(tmp_path / "mapped.vtp"))
    diagonal = np.linalg.norm(patch.max(axis=0) - patch.min(axis=0))
    assert np.abs(mapped - patch).max() < 1e-9 * diagonal


def test_fit_method_chooses_how_each_level_is_fitted(tmp_path):
    # the default (least-squares levels) and the paper's approximation give other lattices; the
    # same method again, the same lattice; a method the tool does not know is refused
    detail_of_spot(tmp_path, 4)
    uv = str(tmp_path / "uv.vtp")
    for method in ("approximation", "least-squares"):
        run("fit", "--input", uv, "--lattice", str(tmp_path / (method + ".vtp")), "--levels", "4",
            "--method", method, "--quiet")
    default = points(read(tmp_path / "lattice.vtp"))
    assert np.array_equal(points(read(tmp_path / "least-squares.vtp")), default)
    assert np.abs(points(read(tmp_path / "approximation.vtp")) - default).max() > 1e-4
    result = run("fit", "--input", uv, "--lattice", str(tmp_path / "x.vtp"), "--method", "mba", expect=2)
    assert "--method" in result.stderr
    # smoothing: another lattice, and the transfer takes it too; a negative one is refused
    run("fit", "--input", uv, "--lattice", str(tmp_path / "smooth.vtp"), "--levels", "4",
        "--smoothing", "0.1", "--quiet")
    assert np.abs(points(read(tmp_path / "smooth.vtp")) - default).max() > 1e-5
    for smoothing in ("0", "0.5"):
        run("transfer", "--source", uv, "--target", uv, "--output", str(tmp_path / ("t" + smoothing + ".vtp")),
            "--levels", "4", "--smoothing", smoothing, "--quiet")
    plain, smoothed = read(tmp_path / "t0.vtp"), read(tmp_path / "t0.5.vtp")
    # (onto itself the patch comes back either way; its detail is another band)
    assert np.abs(points(plain) - points(smoothed)).max() < 1e-9
    detail = [vtk_to_numpy(t.GetPointData().GetArray("Detail")) for t in (plain, smoothed)]
    assert np.abs(detail[0] - detail[1]).max() > 1e-5
    result = run("transfer", "--source", uv, "--target", uv, "--output", str(tmp_path / "x.vtp"),
                 "--smoothing", "-1", expect=2)
    assert "--smoothing" in result.stderr


def test_editing_commands_chain_and_the_detail_follows(tmp_path):
    detail_of_spot(tmp_path, 4)
    patch = points(read(tmp_path / "patch.vtp"))
    diagonal = np.linalg.norm(patch.max(axis=0) - patch.min(axis=0))
    center = patch[np.argmin(np.linalg.norm(patch - patch.mean(axis=0), axis=1))]
    handle = ",".join(str(x) for x in center)
    radius = str(0.15 * diagonal)
    run("twist", "--lattice", str(tmp_path / "lattice.vtp"), "--output", str(tmp_path / "twisted.vtp"),
        "--handle", handle, "--angle", "30", "--radius", radius, "--level", "1", "--quiet")
    twisted = read(tmp_path / "twisted.vtp")
    assert twisted.GetFieldData().GetArray("EditLevel").GetValue(0) == 1
    run("stretch", "--lattice", str(tmp_path / "twisted.vtp"), "--output", str(tmp_path / "stretched.vtp"),
        "--handle", handle, "--move", "0,0,%g" % (0.05 * diagonal), "--radius", radius, "--quiet")
    stroke = tmp_path / "stroke.xyz"
    far = patch[np.argmax(np.linalg.norm(patch - center, axis=1))]
    stroke.write_text("".join("%r %r %r\n" % tuple(center + t * (far - center)) for t in (0.1, 0.25, 0.4)))
    run("sculpt", "--lattice", str(tmp_path / "stretched.vtp"), "--stroke", str(stroke),
        "--output", str(tmp_path / "sculpted.vtp"), "--strength", str(0.02 * diagonal),
        "--width", str(0.1 * diagonal), "--quiet")
    run("map", "--input", str(tmp_path / "detail.vtp"), "--lattice", str(tmp_path / "sculpted.vtp"),
        "--output", str(tmp_path / "edited.vtp"), "--quiet")
    run("resample", "--input", str(tmp_path / "detail.vtp"), "--original", str(tmp_path / "lattice.vtp"),
        "--deformed", str(tmp_path / "sculpted.vtp"), "--output", str(tmp_path / "resampled.vtp"), "--quiet")
    resampled = read(tmp_path / "resampled.vtp")
    inserted = resampled.GetFieldData().GetArray("InsertedPoints").GetValue(0)
    thinned = resampled.GetFieldData().GetArray("ThinnedPoints").GetValue(0)
    assert resampled.GetNumberOfPoints() == len(patch) + inserted - thinned
    assert resampled.GetPointData().GetArray("InputIds") is not None
    moved = np.linalg.norm(points(read(tmp_path / "edited.vtp")) - patch, axis=1)
    assert moved.max() > 0.03 * diagonal  # the stretch alone lifts the handle by 0.05
    assert (moved < 1e-9 * diagonal).sum() > 0.1 * len(moved)  # outside every region nothing moves
    # a small piece of the model pasted back onto the patch rides on the edits too
    run("select", "--input", os.path.join(DATA, "spot.obj"), "--output", str(tmp_path / "piece.vtp"),
        "--seed", handle, "--radius", str(0.1 * diagonal), "--quiet")
    run("paste", "--patch", str(tmp_path / "piece.vtp"), "--host", str(tmp_path / "detail.vtp"),
        "--lattice", str(tmp_path / "lattice.vtp"), "--output", str(tmp_path / "pasted.vtp"),
        "--host-output", str(tmp_path / "rest.vtp"), "--quiet")
    pasted = read(tmp_path / "pasted.vtp")
    covered = pasted.GetFieldData().GetArray("CoveredHostPoints").GetValue(0)
    assert covered > 0 and read(tmp_path / "rest.vtp").GetNumberOfPoints() == len(patch) - covered
    run("map", "--input", str(tmp_path / "pasted.vtp"), "--lattice", str(tmp_path / "lattice.vtp"),
        "--output", str(tmp_path / "pasted-back.vtp"), "--quiet")
    # mapped onto the lattice it was pasted on, the piece is where it was
    assert np.abs(points(read(tmp_path / "pasted-back.vtp")) - points(pasted)).max() < 1e-6 * diagonal


def test_gallery_renders_every_operator(tmp_path):
    result = run("gallery", "--input", os.path.join(DATA, "spot.obj"), "--seed", "0,0,0", "--radius", "0.4",
                 "--output", str(tmp_path), "--image-size", "64", "--quiet")
    for name in ["model-and-patch", "original-front", "original-side", "ffd", "sculpt", "twist", "stretch",
                 "resample", "paste"]:
        assert (tmp_path / (name + ".png")).stat().st_size > 0, name
    assert "inserted" in result.stdout and "covers" in result.stdout


def test_transplant_puts_a_donor_patch_into_a_model(tmp_path):
    model = os.path.join(DATA, "spot.obj")
    result = run("transplant", "--model", model, "--seed", "0,0,0", "--radius", "0.4", "--donor", model,
                 "--donor-seed", "0,0,0", "--donor-radius", "0.4", "--output", str(tmp_path), "--image-size", "64",
                 "--quiet")
    for name in ["region-before", "donor-patch", "transplanted", "transplanted-region", "blend-weight"]:
        assert (tmp_path / (name + ".png")).stat().st_size > 0, name
    transplanted = read(tmp_path / "transplanted-region.vtp")
    assert transplanted.GetPointData().GetArray("BlendWeight") is not None
    assert "donor points" in result.stdout


def test_bad_input_gives_a_message_and_an_exit_code(tmp_path):
    result = run("select", "--input", str(tmp_path / "missing.ply"), "--output", str(tmp_path / "x.vtp"),
                 "--seed", "0,0,0", "--radius", "1", expect=1)
    assert "missing.ply" in result.stderr
    result = run("select", "--input", os.path.join(DATA, "spot.obj"), "--output", str(tmp_path / "x.vtp"),
                 "--seed", "0,0", "--radius", "1", expect=2)
    assert "--seed" in result.stderr
    result = run("fit", "--input", os.path.join(DATA, "spot.obj"), "--lattice", str(tmp_path / "l.vtp"), expect=1)
    assert "UV" in result.stderr
    one = tmp_path / "one.xyz"
    one.write_text("0 0 0\n")
    two = tmp_path / "two.xyz"
    two.write_text("0 0 0\n0.1 0 0\n")
    run("select", "--input", os.path.join(DATA, "spot.obj"), "--output", str(tmp_path / "p.vtp"),
        "--seed", "0,0,0", "--radius", "0.4", "--quiet")
    run("parameterize", "--input", str(tmp_path / "p.vtp"), "--output", str(tmp_path / "uv.vtp"), "--quiet")
    result = run("transfer", "--source", str(tmp_path / "uv.vtp"), "--target", str(tmp_path / "uv.vtp"),
                 "--output", str(tmp_path / "t.vtp"), "--source-features", str(one), "--target-features", str(two),
                 "--quiet", expect=1)
    assert "feature" in result.stderr
    result = run("frobnicate", expect=2)
    assert "unknown command" in result.stderr
    # a radius covering the whole closed model: not disk-like
    result = run("select", "--input", os.path.join(DATA, "spot.obj"), "--output", str(tmp_path / "x.vtp"),
                 "--seed", "0,0,0", "--radius", "100", expect=1)
    assert "disk" in result.stderr
    assert not (tmp_path / "x.vtp").exists()


def test_select_on_a_point_cloud_follows_the_reconstructed_surface(tmp_path):
    # the bunny's vertices as a bare point cloud: the patch follows the faces of the surface
    # reconstructed through them, which it carries; --rim-only selects by the rim
    bunny = vtk_to_numpy(_read_obj(os.path.join(DATA, "stanford-bunny.obj")).GetPoints().GetData())
    cloud = tmp_path / "bunny.xyz"
    np.savetxt(cloud, bunny)
    seed = ",".join(repr(float(c)) for c in bunny[2000])
    for flag in ([], ["--rim-only"]):
        output = tmp_path / ("patch%s.vtp" % len(flag))
        result = run("select", "--input", str(cloud), "--output", str(output), "--seed", seed, "--radius", "0.02",
                     "--quiet", *flag)
        patch = read(output)
        assert patch.GetFieldData().GetArray("SurfaceReconstructed").GetValue(0) == (0 if flag else 1), flag
        assert (patch.GetNumberOfPolys() > patch.GetNumberOfPoints()) == (not flag), flag
        assert ("surface reconstructed" in result.stderr) == (not flag), result.stderr


def test_select_reads_a_scan_with_its_fields(tmp_path):
    # the bunny's LAS read by the tool: the patch's points are scan points, with their
    # intensities and classes (the patch goes to VTP, which holds the stages' arrays)
    las = os.path.join(DATA, "scans", "bunny.las")
    patch = tmp_path / "patch.vtp"
    run("select", "--input", las, "--output", str(patch), "--seed", "-0.0275,0.1002,0.0435", "--radius", "0.02",
        "--quiet")
    selected = read(patch)
    assert selected.GetNumberOfPoints() > 100
    source = pointdetail.vtkScanReader()
    source.SetFileName(las)
    source.Update()
    scan = source.GetOutput()
    ids = vtk_to_numpy(selected.GetPointData().GetArray("OriginalIds"))
    for name in ("Intensity", "Classification", "GPSTime" if scan.GetPointData().GetArray("GPSTime") else "Colors"):
        mine = vtk_to_numpy(selected.GetPointData().GetArray(name))
        assert np.array_equal(mine, vtk_to_numpy(scan.GetPointData().GetArray(name))[ids]), name
    assert np.abs(vtk_to_numpy(selected.GetPoints().GetData()) - vtk_to_numpy(scan.GetPoints().GetData())[ids]).max() == 0


def las_records(path):
    """a LAS file's header, its variable-length records and its point records as rows of bytes"""
    data = open(path, "rb").read()
    header_size = int.from_bytes(data[94:96], "little")
    offset = int.from_bytes(data[96:100], "little")
    length = int.from_bytes(data[105:107], "little")
    count = int.from_bytes(data[107:111], "little") or int.from_bytes(data[247:255], "little")
    records = np.frombuffer(data[offset:offset + count * length], dtype=np.uint8).reshape(count, length)
    return data[:header_size], data[header_size:offset], records


def same_layout(header, other):
    """the same version, point format, record length, scale and offset"""
    return header[24:26] == other[24:26] and header[104:107] == other[104:107] and header[131:179] == other[131:179]


def test_the_main_job_writes_an_edited_scan_back_record_for_record(tmp_path):
    # the bunny's LAS through the whole job: the edited model comes back as a LAS whose
    # untouched points' records are the input's to the byte, and whose moved points differ in
    # their X, Y, Z (the record's first 12 bytes) only
    las = os.path.join(DATA, "scans", "bunny.las")
    run("run", "--input", las, "--output", str(tmp_path), "--no-render", "--quiet")
    head, vlrs, before = las_records(las)
    head_after, vlrs_after, after = las_records(tmp_path / "edited-model.las")
    assert after.shape == before.shape
    assert vlrs_after == vlrs, "the variable-length records changed"
    assert same_layout(head_after, head), "the version, point format, scale or offset changed"
    moved = np.any(after[:, :12] != before[:, :12], axis=1)
    patch = read(tmp_path / "patch.vtp").GetNumberOfPoints()
    assert 0.5 * patch < moved.sum() <= patch, (moved.sum(), patch)
    assert np.array_equal(after[:, 12:], before[:, 12:]), "a field other than X, Y, Z changed"
    assert np.array_equal(after[~moved], before[~moved])


def test_transplant_on_a_scan_keeps_the_rest_of_it_record_for_record(tmp_path):
    # the model without the region, from the bunny's LAS: the scan's own records, in order,
    # less the region's
    las = os.path.join(DATA, "scans", "bunny.las")
    seed = "-0.0275,0.1002,0.0435"
    run("transplant", "--model", las, "--seed", seed, "--radius", "0.02", "--donor", las,
        "--donor-seed", seed, "--donor-radius", "0.02", "--output", str(tmp_path), "--no-render", "--quiet")
    head, vlrs, scan = las_records(las)
    head_rest, vlrs_rest, rest = las_records(tmp_path / "model-without-region.las")
    assert vlrs_rest == vlrs and same_layout(head_rest, head)
    assert 0 < len(rest) < len(scan)
    region = len(scan) - len(rest)
    assert region > 100
    k = 0  # each of the rest's records is the scan's next one left
    for record in rest:
        while k < len(scan) and not np.array_equal(scan[k], record):
            k += 1
        assert k < len(scan), "a record of the rest is not the scan's"
        k += 1


def detail_of_bunny_scan(tmp_path):
    """select, parameterize, fit and extract on the bunny's LAS, and a stretch that opens one side
    of the patch and piles the other up: the LAS's path; patch.vtp, lattice.vtp, detail.vtp and
    stretched.vtp"""
    las = os.path.join(DATA, "scans", "bunny.las")
    seed = "-0.0275,0.1002,0.0435"
    run("select", "--input", las, "--output", str(tmp_path / "patch.vtp"), "--seed", seed,
        "--radius", "0.025", "--quiet")
    run("parameterize", "--input", str(tmp_path / "patch.vtp"), "--output", str(tmp_path / "uv.vtp"), "--quiet")
    run("fit", "--input", str(tmp_path / "uv.vtp"), "--lattice", str(tmp_path / "lattice.vtp"),
        "--levels", "4", "--quiet")
    run("extract", "--input", str(tmp_path / "uv.vtp"), "--lattice", str(tmp_path / "lattice.vtp"),
        "--output", str(tmp_path / "detail.vtp"), "--quiet")
    run("stretch", "--lattice", str(tmp_path / "lattice.vtp"), "--output", str(tmp_path / "stretched.vtp"),
        "--handle", seed, "--move", "0,-0.015,0", "--radius", "0.02", "--quiet")
    return las


def test_map_writes_the_edited_patch_back_into_the_scan(tmp_path):
    # map --model: the scan with the mapped patch in place, record for record
    las = detail_of_bunny_scan(tmp_path)
    run("map", "--input", str(tmp_path / "detail.vtp"), "--lattice", str(tmp_path / "stretched.vtp"),
        "--output", str(tmp_path / "mapped.vtp"), "--model", las, "--model-output",
        str(tmp_path / "edited.las"), "--quiet")
    head, vlrs, before = las_records(las)
    head_after, vlrs_after, after = las_records(tmp_path / "edited.las")
    assert after.shape == before.shape and vlrs_after == vlrs and same_layout(head_after, head)
    moved = np.any(after[:, :12] != before[:, :12], axis=1)
    ids = vtk_to_numpy(read(tmp_path / "patch.vtp").GetPointData().GetArray("OriginalIds"))
    assert not moved[np.setdiff1d(np.arange(len(before)), ids)].any(), "a point off the patch moved"
    assert moved[ids].sum() > 0.5 * len(ids)
    assert np.array_equal(after[:, 12:], before[:, 12:]), "a field other than X, Y, Z changed"
    # only one of --model and --model-output: refused before anything runs
    result = run("map", "--input", str(tmp_path / "detail.vtp"), "--lattice", str(tmp_path / "stretched.vtp"),
                 "--output", str(tmp_path / "mapped.vtp"), "--model", las, expect=2)
    assert "--model-output" in result.stderr


def test_resample_writes_the_resampled_patch_back_into_the_scan(tmp_path):
    # resample --model: the scan less the thinned points, plus the inserted samples with their
    # fields interpolated (the class the nearest's); every other record the scan's, in order
    las = detail_of_bunny_scan(tmp_path)
    run("resample", "--input", str(tmp_path / "detail.vtp"), "--original", str(tmp_path / "lattice.vtp"),
        "--deformed", str(tmp_path / "stretched.vtp"), "--output", str(tmp_path / "resampled.vtp"),
        "--thinning-ratio", "0.8", "--model", las, "--model-output", str(tmp_path / "resampled.las"), "--quiet")
    resampled = read(tmp_path / "resampled.vtp")
    inserted = int(resampled.GetFieldData().GetArray("InsertedPoints").GetValue(0))
    thinned = int(resampled.GetFieldData().GetArray("ThinnedPoints").GetValue(0))
    assert inserted > 10 and thinned > 10, (inserted, thinned)
    head, vlrs, before = las_records(las)
    head_after, vlrs_after, after = las_records(tmp_path / "resampled.las")
    assert vlrs_after == vlrs and same_layout(head_after, head)
    assert len(after) == len(before) - thinned + inserted
    kept_ids = vtk_to_numpy(resampled.GetPointData().GetArray("OriginalIds"))
    patch_ids = vtk_to_numpy(read(tmp_path / "patch.vtp").GetPointData().GetArray("OriginalIds"))
    gone = np.setdiff1d(patch_ids, kept_ids[kept_ids >= 0])
    assert len(gone) == thinned
    stay = np.setdiff1d(np.arange(len(before)), gone)
    kept = after[:len(stay)]
    assert np.array_equal(kept[:, 12:], before[stay, 12:]), "a kept point's field other than X, Y, Z changed"
    off_patch = ~np.isin(stay, patch_ids)
    assert np.array_equal(kept[off_patch], before[stay[off_patch]]), "a record off the patch changed"
    # the kept patch points are where the resampling put them (to the file's scale)
    scale = np.frombuffer(head[131:155], dtype="<f8")
    # the inserted samples: the class and the intensity among those of the scan's points near them
    scan = pointdetail.vtkScanReader()
    scan.SetFileName(str(tmp_path / "resampled.las"))
    scan.Update()
    out = scan.GetOutput()
    xyz = points(out)
    classes = vtk_to_numpy(out.GetPointData().GetArray("Classification"))
    intensity = vtk_to_numpy(out.GetPointData().GetArray("Intensity")).astype(float)
    at = np.searchsorted(stay, kept_ids[kept_ids >= 0])
    assert np.all(np.abs(xyz[at] - points(resampled)[kept_ids >= 0]) <= 0.51 * scale)
    row = np.argsort(patch_ids)  # the patch's row of each kept point
    row = row[np.searchsorted(patch_ids[row], kept_ids[kept_ids >= 0])]
    assert np.linalg.norm(xyz[at] - points(read(tmp_path / "patch.vtp"))[row], axis=1).max() > 0.005, "nothing moved"
    for k in range(len(stay), len(after)):
        near = np.argsort(np.linalg.norm(xyz[:len(stay)] - xyz[k], axis=1))[:12]
        assert classes[k] in classes[near], k
        assert intensity[near].min() <= intensity[k] <= intensity[near].max(), k


def test_text_columns_named_on_the_command_line(tmp_path):
    # a text file without a header line: --columns names its columns, before or after the command
    grid = np.array([(x, y, 0.01 * np.sin(x + y), 10 * x + y, 200, 100, 50)
                     for x in range(20) for y in range(20)], dtype=float)
    cloud = tmp_path / "cloud.txt"
    cloud.write_text("".join("%g %g %g %d %d %d %d\n" % tuple(row) for row in grid))
    for before in (True, False):
        columns = ["--columns", "x,y,z,intensity,r,g,b"]
        arguments = ["select", "--input", str(cloud), "--output", str(tmp_path / "patch.vtp"),
                     "--seed", "10,10,0", "--radius", "4", "--quiet"]
        run(*(columns + arguments if before else arguments + columns))
        patch = read(tmp_path / "patch.vtp")
        ids = vtk_to_numpy(patch.GetPointData().GetArray("OriginalIds"))
        assert len(ids) > 30
        assert np.array_equal(vtk_to_numpy(patch.GetPointData().GetArray("Intensity")), grid[ids, 3])
        assert np.array_equal(vtk_to_numpy(patch.GetPointData().GetArray("Colors")), grid[ids, 4:7])
    # without them, seven values a line are x y z intensity r g b too; a wrong count is refused
    result = run("select", "--input", str(cloud), "--output", str(tmp_path / "patch.vtp"),
                 "--seed", "10,10,0", "--radius", "4", "--columns", "x,y,z,intensity", "--quiet", expect=1)
    assert "cloud.txt:1" in result.stderr and "4 values" in result.stderr


def test_select_on_a_point_cloud_takes_the_reconstructed_rims_loop(tmp_path):
    # the bunny's vertices as a bare point cloud, a patch over the base of its ears (where the
    # surface reconstructed through the points gives no disk): the loop is the boundary of the
    # rim reconstructed, unless --polar-loop asks for the rim's polar order
    bunny = vtk_to_numpy(_read_obj(os.path.join(DATA, "stanford-bunny.obj")).GetPoints().GetData())
    cloud = tmp_path / "bunny.xyz"
    np.savetxt(cloud, bunny)
    seed = ",".join(repr(float(c)) for c in bunny[15772])
    loops = {}
    for flag in ([], ["--polar-loop"]):
        output = tmp_path / ("patch%s.vtp" % len(flag))
        result = run("select", "--input", str(cloud), "--output", str(output), "--seed", seed, "--radius", "0.03",
                     "--quiet", *flag)
        patch = read(output)
        reconstructed = patch.GetFieldData().GetArray("BoundaryReconstructed").GetValue(0)
        assert reconstructed == (0 if flag else 1), flag
        assert ("reconstructed" in result.stderr) == (not flag), result.stderr
        loop = vtk_to_numpy(patch.GetPointData().GetArray("BoundaryIndex"))
        ids = vtk_to_numpy(patch.GetPointData().GetArray("OriginalIds"))
        loops[bool(flag)] = sorted(ids[loop >= 0].tolist())
    assert loops[False] != loops[True]


def _read_obj(path):
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    reader = vtkOBJReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def test_loops_renders_both_loops_judged_by_the_faces(tmp_path):
    bunny = vtk_to_numpy(_read_obj(os.path.join(DATA, "stanford-bunny.obj")).GetPoints().GetData())
    seed = ",".join(repr(float(c)) for c in bunny[15772])
    result = run("loops", "--input", os.path.join(DATA, "stanford-bunny.obj"), "--seed", seed,
                 "--output", str(tmp_path), "--image-size", "120", "--quiet")
    folded = {}
    for line in result.stdout.splitlines():
        name, rest = line.split(" loop: ")
        folded[name] = int(rest.split()[0])
    assert folded["polar"] > 100 and folded["reconstructed"] <= 5, result.stdout
    for name in ("loop-polar.png", "loop-reconstructed.png"):
        assert (tmp_path / name).stat().st_size > 0, name
    # the rendering commands check their image size alike
    for command in ("loops", "gallery", "run"):
        result = run(command, "--output", str(tmp_path / "x"), "--image-size", "8", expect=2)
        assert "--image-size" in result.stderr and "between 16 and 8192" in result.stderr, command
    # a point cloud has no faces to judge by
    cloud = tmp_path / "bunny.xyz"
    np.savetxt(cloud, bunny)
    result = run("loops", "--input", str(cloud), "--output", str(tmp_path), "--quiet", expect=1)
    assert "no faces" in result.stderr


def test_help_comes_from_the_declared_options():
    listing = run("--help").stdout
    commands = [line.split()[0] for line in listing.split("Subcommands:")[1].splitlines()
                if line.startswith("  ")]
    assert "run" in commands and "resample" in commands and len(commands) >= 18, listing
    for command in commands:
        text = run(command, "--help").stdout
        assert "--quiet" in text, command  # every command takes it, and says so
        assert "Usage: pointdetail " + command in text, command
    twist = run("twist", "--help").stdout
    assert "--angle DEGREES=0" in twist and "--falloff F=0.7" in twist, twist
    assert "REQUIRED" in twist.split("--handle")[1].splitlines()[0], twist
    assert run("--version").stdout.startswith("pointdetail ")
    result = run("map", "--input", "x.vtp", "--lattice", "l.vtp", "--output", "o.vtp", "--frobnicate", "1",
                 expect=2)
    assert "--frobnicate" in result.stderr and "pointdetail map --help" in result.stderr
    result = run("map", "--input", "x.vtp", "--lattice", "l.vtp", "--output", "o.vtp", "--scale", "nan",
                 expect=2)
    assert "--scale" in result.stderr and "finite" in result.stderr


def _write_height_field(path, n):
    """n random points of a wavy height field over [0,1]^2, with their UV"""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    uv = np.random.default_rng(7).random((n, 2))
    xyz = np.column_stack([uv, 0.1 * np.sin(7 * uv[:, 0]) * np.cos(5 * uv[:, 1])])
    data = vtkPolyData()
    coordinates = vtkPoints()
    coordinates.SetData(numpy_to_vtk(xyz, deep=True))
    data.SetPoints(coordinates)
    array = numpy_to_vtk(uv, deep=True)
    array.SetName("UV")
    data.GetPointData().AddArray(array)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(data)
    assert writer.Write() == 1


def test_the_thread_count_changes_nothing_but_the_time(tmp_path):
    # --threads before or after the command; the results are the same bit for bit on one thread
    # as on several: a patch, its UV, and a base surface fitted to 100k points (enough for the
    # fit's sums to be split over threads)
    model = os.path.join(DATA, "spot.obj")
    field = tmp_path / "field.vtp"
    _write_height_field(field, 100000)
    outputs = {}
    for threads, where in ((1, "before"), (3, "after")):
        patch, uv, lattice, fitted = (tmp_path / ("%s-%d.vtp" % (name, threads))
                                      for name in ("patch", "uv", "lattice", "fitted"))
        for command in (["select", "--input", model, "--output", str(patch), "--seed", "0,0,0", "--radius", "0.4"],
                        ["parameterize", "--input", str(patch), "--output", str(uv)],
                        ["fit", "--input", str(uv), "--lattice", str(lattice), "--levels", "4"],
                        ["fit", "--input", str(field), "--lattice", str(fitted), "--levels", "6"]):
            option = ["--threads", str(threads)]
            run(*(option + command if where == "before" else command + option), "--quiet")
        outputs[threads] = (points(read(uv)), vtk_to_numpy(read(uv).GetPointData().GetArray("UV")),
                            points(read(lattice)), points(read(fitted)))
    for one, several in zip(outputs[1], outputs[3]):
        assert np.array_equal(one, several), np.abs(one - several).max()
    result = run("--threads", "0", "select", expect=2)
    assert "--threads" in result.stderr


def test_the_threads_the_stages_take():
    # --threads, else VTK_SMP_MAX_THREADS, else the machine's cores shared among the MPI ranks on it
    def stages(*arguments, **environment):
        clean = {k: v for k, v in os.environ.items() if k not in ("VTK_SMP_MAX_THREADS", "OMPI_COMM_WORLD_LOCAL_SIZE")}
        clean.update(environment)
        result = subprocess.run([TOOL, *arguments, "--version"], capture_output=True, text=True, env=clean, timeout=60)
        assert result.returncode == 0, result.stderr
        line = result.stdout.splitlines()[1]
        assert line.startswith("VTK "), result.stdout
        return int(line.split("the stages on ")[1].split()[0]), line

    cores = os.cpu_count()
    assert stages()[0] == cores
    assert stages("--threads", "3")[0] == 3
    assert stages(VTK_SMP_MAX_THREADS="2")[0] == 2
    assert stages("--threads", "3", VTK_SMP_MAX_THREADS="2")[0] == 3  # the option first
    assert stages(OMPI_COMM_WORLD_LOCAL_SIZE="2")[0] == max(1, cores // 2)
    threads, line = stages("--threads", "3")
    if "Sequential" not in line:  # (VTK's own threads follow the option where it has threads)
        assert "on 3 threads" in line, line


def test_a_failing_stage_says_why_once(tmp_path):
    # the filter's own message, on one line: not VTK's log line with an address, nor the
    # executive's dump of the request
    result = run("fit", "--input", os.path.join(DATA, "spot.obj"), "--lattice", str(tmp_path / "l.vtp"),
                 "--quiet", expect=1)
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("pointdetail fit: error: ") and '"UV"' in lines[0], result.stderr
    assert "0x" not in result.stderr and "REQUEST_DATA" not in result.stderr


def test_the_command_line_refuses_what_it_cannot_do(tmp_path):
    detail_of_spot(tmp_path, 3)
    spot = os.path.join(DATA, "spot.obj")
    uv, lattice = str(tmp_path / "uv.vtp"), str(tmp_path / "lattice.vtp")
    out = str(tmp_path / "out.vtp")
    # a seed far off the model
    result = run("select", "--input", spot, "--output", out, "--seed", "10,10,10", "--radius", "0.4",
                 "--quiet", expect=1)
    assert "put the seed on the model" in result.stderr, result.stderr
    # values out of range, and formats that cannot hold the arrays the next stage reads
    refused = [
        (["parameterize", "--input", uv, "--output", out, "--simplified", "-5"], "--simplified"),
        (["fit", "--input", uv, "--lattice", out, "--levels", "0"], "--levels"),
        (["transfer", "--source", uv, "--target", uv, "--output", out, "--levels", "0"], "--levels"),
        (["mix", "--target", uv, "--first", uv, "--second", uv, "--output", out, "--weight", "1.5"],
         "--weight"),
        (["fit", "--input", uv, "--lattice", str(tmp_path / "l.ply")], "VTP"),
        (["extract", "--input", uv, "--lattice", lattice, "--output", str(tmp_path / "d.ply")], "VTP"),
        (["twist", "--lattice", lattice, "--output", out, "--handle", "0,0,0"], "--angle"),
        (["twist", "--lattice", lattice, "--output", out, "--handle", "0,0,0", "--angle", "0"], "--angle"),
        (["stretch", "--lattice", lattice, "--output", out, "--handle", "0,0,0", "--move", "0,0,1",
          "--path", lattice], "--path"),
    ]
    for arguments, named in refused:
        result = run(*arguments, "--quiet", expect=2)
        assert named in result.stderr, (arguments, result.stderr)
        assert not os.path.exists(out), arguments
    # edits that would do nothing, or not where asked
    centre = ",".join(repr(float(c)) for c in points(read(uv)).mean(axis=0))
    result = run("twist", "--lattice", lattice, "--output", out, "--handle", centre, "--angle", "30",
                 "--radius", "0", "--quiet", expect=1)
    assert "radius" in result.stderr and "positive" in result.stderr, result.stderr
    stroke = tmp_path / "stroke.xyz"
    stroke.write_text("10 10 10\n10.5 10 10\n")
    result = run("sculpt", "--lattice", lattice, "--stroke", str(stroke), "--output", out, "--quiet",
                 expect=1)
    assert "not on the patch" in result.stderr, result.stderr
    assert not os.path.exists(out)
