"""Every command the README prints, run as printed, in order, from a checkout's root with
../shared beside it: a temporary directory laid out like one (main/ the working directory,
shared/ a link to the real shared directory). Each must exit 0 and write its outputs, non-empty;
and the examples' values must make sense for their data: an edit's handle lies on its patch,
its radius inside the patch and its move a fraction of the patch's size, and what it moves is
local (much of the patch stays put), the detail mapped back onto an unedited lattice gives the
patch back, a transferred, mixed or blended detail stays at the target's scale, and the figures
the README quotes from the loops command are what it prints.

The README's fenced blocks that hold a `pointdetail ...` command are run whole, command by
command (mkdir, here-documents, ...); an inline `pointdetail ...` with options must be one of
them (or `--help`, which is run too). POINTDETAIL_README points the test at another README
(a scratch copy, to see it fail). The image sizes are run as printed: all four rendering
commands together take under 15 s."""

import os
import re
import shlex
import shutil
import subprocess
import sys

import numpy as np
import pointdetail
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOPLY import vtkPLYReader

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "Common"))
import readme_blocks  # noqa: E402

README = os.environ.get("POINTDETAIL_README", readme_blocks.README)
SHARED = os.path.dirname(os.path.abspath(os.environ["POINTDETAIL_SHARED_DATA_DIR"]))
# the options of the tool that take no value (the others take one)
FLAGS = {"quiet", "no-widen", "polar-loop", "rim-only", "fold-overs", "simplified-subset", "no-projection", "belt",
         "no-render", "help"}
# the commands that write a directory of results and PNG renderings, and their default one
RENDERING = {"run": "pointdetail-run", "gallery": "pointdetail-gallery", "loops": "pointdetail-loops",
             "transplant": "pointdetail-transplant"}


class Command:
    """One command of a README block: its text as printed, and for `pointdetail` its parts."""

    def __init__(self, heading, text):
        self.heading, self.text = heading, text
        self.name, self.options = None, {}
        if text.startswith("pointdetail "):
            words = shlex.split(text.replace("\\\n", " "))
            self.name = words[1]
            rest = words[2:]
            while rest:
                word = rest.pop(0)
                assert word.startswith("--"), "README (%s): %r: stray %r" % (heading, text, word)
                key, _, value = word[2:].partition("=")
                if not value and key not in FLAGS:
                    value = rest.pop(0)
                self.options[key] = value

    def __repr__(self):
        return "README (%s): %s" % (self.heading, self.text)

    def outputs(self):
        """(files, directories) the command writes."""
        if self.name is None:
            return [m.group(1) for m in re.finditer(r"(?<![<>&\d])>\s*([^\s<>|;&]+)", self.text.split("\n")[0])], []
        if self.name in RENDERING:
            return [], [self.options.get("output", RENDERING[self.name])]
        files = [self.options[k] for k in ("output", "host-output", "base", "model-output") if k in self.options]
        if self.name in ("fit", "transfer") and "lattice" in self.options:
            files.append(self.options["lattice"])
        return files, []


def readme_commands(path=README):
    """Every command of the blocks that hold a `pointdetail` command, in the README's order."""
    found = []
    for heading, language, text in readme_blocks.blocks(path):
        block = readme_blocks.commands(text)
        if any(c.startswith("pointdetail ") for c in block):
            assert language == "sh", "README (%s): a block of pointdetail commands is ```%s, not ```sh" % (heading, language)
            found.extend(Command(heading, c) for c in block)
    return found


def read(path):
    if path.endswith(".ply"):
        reader = vtkPLYReader()
    else:
        reader = pointdetail.vtkPointDetailXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    assert data.GetNumberOfPoints() > 0, path
    return data


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)


def diagonal(xyz):
    return float(np.linalg.norm(xyz.max(axis=0) - xyz.min(axis=0)))


def numbers(text):
    return np.array([float(x) for x in text.split(",")])


class Ran:
    """The commands, run; paths relative to the checkout, read from it."""

    def __init__(self, commands, checkout):
        self.commands, self.checkout = commands, checkout
        self.stdout = {}

    def path(self, relative):
        return os.path.join(self.checkout, relative)

    def read(self, relative):
        return read(self.path(relative))

    def named(self, name):
        return [c for c in self.commands if c.name == name]

    def producer(self, relative):
        """The last command that writes this file (the README writes each once)."""
        writers = [c for c in self.commands if relative in c.outputs()[0]]
        assert writers, "no README command writes %s" % relative
        return writers[-1]

    def patch_of_lattice(self, lattice):
        """The points the lattice was fitted to, their bounding box diagonal."""
        fit = self.producer(lattice)
        assert fit.name == "fit", "%s: the lattice %s comes from %r, not from a fit" % (fit, lattice, fit.name)
        patch = points(self.read(fit.options["input"]))
        return patch, diagonal(patch)

    def mappings_of(self, edit):
        """(before, after) point arrays of every `map` of the edited lattice that maps the detail
        extracted over the lattice the edit started from."""
        found = []
        for mapping in self.named("map"):
            if mapping.options["lattice"] != edit.options["output"]:
                continue
            extraction = self.producer(mapping.options["input"])
            if extraction.name == "extract" and extraction.options["lattice"] == edit.options["lattice"]:
                before = points(self.read(mapping.options["input"]))
                after = points(self.read(mapping.options["output"]))
                assert before.shape == after.shape, mapping
                found.append((mapping, before, after))
        assert found, "%r: the README maps no detail onto its lattice %s" % (edit, edit.options["output"])
        return found


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    """Run every command in a fresh checkout-like directory; fail at the first that fails."""
    tool = shutil.which("pointdetail")
    assert tool, "pointdetail is not on PATH"
    if "POINTDETAIL_TOOL" in os.environ:  # the build tree's, not an installed one
        assert os.path.samefile(tool, os.environ["POINTDETAIL_TOOL"]), (tool, os.environ["POINTDETAIL_TOOL"])
    root = tmp_path_factory.mktemp("readme")
    checkout = root / "main"
    checkout.mkdir()
    os.symlink(SHARED, root / "shared")
    commands = readme_commands()
    assert len([c for c in commands if c.name]) >= 20, "the README lost its commands: %r" % commands
    result = Ran(commands, str(checkout))
    for command in commands:
        run = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", command.text], cwd=str(checkout),
                             capture_output=True, text=True, timeout=600)
        assert run.returncode == 0, "%r\nexit code %d\nstdout:\n%s\nstderr:\n%s" % (
            command, run.returncode, run.stdout[-3000:], run.stderr[-3000:])
        result.stdout[id(command)] = run.stdout
        files, directories = command.outputs()
        for name in files:
            path = checkout / name
            assert path.is_file() and path.stat().st_size > 0, "%r: wrote no %s" % (command, name)
        for name in directories:
            written = sorted((checkout / name).iterdir()) if (checkout / name).is_dir() else []
            assert any(p.suffix == ".png" for p in written) or "no-render" in command.options, \
                "%r: no PNG in %s" % (command, name)
            for path in written:
                assert path.stat().st_size > 0, "%r: %s is empty" % (command, path)
    return result


def subcommands():
    """The subcommands `pointdetail --help` lists."""
    listed = re.findall(r"^  ([a-z]+)  ", subprocess.run(["pointdetail", "--help"], capture_output=True, text=True,
                                                          check=True).stdout, re.M)
    assert len(listed) >= 18, listed
    return listed


def test_every_command_runs_as_printed(ran):
    names = {c.name for c in ran.commands if c.name}
    assert set(subcommands()) <= names, "the README runs no %s" % sorted(set(subcommands()) - names)


def test_the_synopsis_lists_every_subcommand(ran):
    listed = {span for heading, span in readme_blocks.inline_code(README) if heading == "The command-line tool"}
    missing = [c for c in subcommands() if c not in listed]
    assert not missing, "the README's command-line section does not list %s" % missing


def test_inline_commands_are_run_or_name_a_subcommand(ran):
    names = set(subcommands())
    printed = {" ".join(c.text.replace("\\\n", " ").split()) for c in ran.commands}
    for heading, span in readme_blocks.inline_code(README):
        words = span.split()
        if words[0] != "pointdetail" or span in printed:
            continue
        if words[1:] in ([], ["<command>", "[options]"], ["<command>", "--help"]):
            continue
        if words[1:] == ["--help"] or (len(words) == 3 and words[2] == "--help"):
            assert len(words) == 2 or words[1] in names, "README (%s): `%s`: no such subcommand" % (heading, span)
            subprocess.run(words, capture_output=True, check=True)
            continue
        assert len(words) == 2 and words[1] in names, (
            "README (%s): `%s` is neither a subcommand's name nor a command a ```sh block runs: "
            "put it in a block" % (heading, span))


def test_the_detail_mapped_onto_its_own_lattice_gives_the_patch_back(ran):
    checked = 0
    for mapping in ran.named("map"):
        lattice = mapping.options["lattice"]
        extraction = ran.producer(mapping.options["input"])
        if ran.producer(lattice).name != "fit" or extraction.name != "extract" or extraction.options["lattice"] != lattice:
            continue
        patch = points(ran.read(extraction.options["input"]))
        mapped = points(ran.read(mapping.options["output"]))
        assert np.abs(mapped - patch).max() < 1e-5 * diagonal(patch), mapping
        checked += 1
    assert checked, "the README maps no detail back onto the lattice it was extracted over"


def check_local(edit, before, after, size):
    """The edit moves a region of the patch visibly and leaves a good share of it (nearly) still,
    where a move of the whole patch would move every point alike."""
    moved = np.linalg.norm(after - before, axis=1)
    assert moved.max() > 0.02 * size, "%r: moves nothing visibly (%g of a patch of %g)" % (edit, moved.max(), size)
    still = (moved < 0.01 * moved.max()).mean()
    assert still > 0.25, "%r: not local: only %.0f%% of the patch stays put" % (edit, 100 * still)
    assert (moved > 0.5 * moved.max()).sum() >= 3, "%r: moves a stray point, not a region" % edit
    return moved


def check_handle(edit, patch, size):
    handle = numbers(edit.options["handle"])
    radius = float(edit.options["radius"])
    distance = np.linalg.norm(patch - handle, axis=1)
    assert distance.min() < 0.05 * size, "%r: the handle is %g off a patch of %g" % (edit, distance.min(), size)
    assert 0.05 * size < radius < 0.5 * size, "%r: radius %g for a patch of %g" % (edit, radius, size)
    assert (distance > radius).mean() > 0.25, "%r: the radius %g takes in nearly all the patch" % (edit, radius)
    return handle, radius, distance


def test_the_twists_and_stretches_are_local_edits_of_their_patches(ran):
    edits = ran.named("twist") + ran.named("stretch")
    assert edits
    for edit in edits:
        patch, size = ran.patch_of_lattice(edit.options["lattice"])
        for mapping, before, after in ran.mappings_of(edit):
            moved = check_local(mapping, before, after, size)
            handle, radius, _ = check_handle(edit, patch, size)
            near = np.linalg.norm(before - handle, axis=1) < 0.25 * radius
            if edit.name == "stretch":
                move = np.linalg.norm(numbers(edit.options["move"]))
                assert 0.01 * size < move < 0.3 * size, "%r: a move of %g on a patch of %g" % (edit, move, size)
                # the points at the handle go (nearly) the whole way, the farthest hardly
                assert near.any() and np.median(moved[near]) > 0.8 * move, edit
            else:
                angle = np.radians(abs(float(edit.options["angle"])))
                assert 5 < np.degrees(angle) <= 180, edit
                assert moved.max() < 2 * np.sin(angle / 2) * radius * 1.2, edit
                # about the handle: what is at the handle turns in place
                assert near.any() and moved[near].min() < 0.2 * moved.max(), edit


def test_the_sculpt_and_ffd_are_local_and_reach_their_targets(ran):
    for edit in ran.named("sculpt"):
        patch, size = ran.patch_of_lattice(edit.options["lattice"])
        stroke = points(ran.read(edit.options["stroke"])) if not edit.options["stroke"].endswith(".xyz") else \
            np.loadtxt(ran.path(edit.options["stroke"]), ndmin=2)[:, :3]
        assert np.linalg.norm(patch[:, None] - stroke[None], axis=2).min(axis=0).max() < 0.05 * size, \
            "%r: the stroke leaves the patch" % edit
        strength, width = float(edit.options["strength"]), float(edit.options["width"])
        assert 0.01 * size < strength < 0.2 * size and 0.05 * size < width < 0.5 * size, edit
        for mapping, before, after in ran.mappings_of(edit):
            moved = check_local(mapping, before, after, size)
            assert 0.5 * strength < moved.max() < 1.5 * strength, (edit, moved.max())
    for edit in ran.named("ffd"):
        patch, size = ran.patch_of_lattice(edit.options["lattice"])
        constraints = ran.read(edit.options["constraints"])
        targets = points(constraints)
        where = vtk_to_numpy(constraints.GetPointData().GetArray("UV"))
        for mapping, before, after in ran.mappings_of(edit):
            check_local(mapping, before, after, size)
            uv = vtk_to_numpy(ran.read(mapping.options["input"]).GetPointData().GetArray("UV"))
            for target, at in zip(targets, where):
                k = np.argmin(np.linalg.norm(uv - at, axis=1))
                start, end = np.linalg.norm(before[k] - target), np.linalg.norm(after[k] - target)
                assert 0.02 * size < start < 0.3 * size, "%r: a target %g away on a patch of %g" % (edit, start, size)
                assert end < 0.25 * start, "%r: the point at UV %s went from %g to %g off its target" % (edit, at, start, end)


def test_paste_and_resample_make_sense(ran):
    for paste in ran.named("paste"):
        pasted = ran.read(paste.options["output"])
        host = ran.read(paste.options["host"])
        covered = pasted.GetFieldData().GetArray("CoveredHostPoints").GetValue(0)
        assert 0 < covered < host.GetNumberOfPoints(), paste
        if "host-output" in paste.options:
            assert ran.read(paste.options["host-output"]).GetNumberOfPoints() == host.GetNumberOfPoints() - covered
    for resample in ran.named("resample"):
        resampled = ran.read(resample.options["output"])
        before = ran.read(resample.options["input"]).GetNumberOfPoints()
        inserted = resampled.GetFieldData().GetArray("InsertedPoints").GetValue(0)
        thinned = resampled.GetFieldData().GetArray("ThinnedPoints").GetValue(0)
        assert inserted + thinned > 0, "%r: the edit needed no resampling" % resample
        assert resampled.GetNumberOfPoints() == before + inserted - thinned, resample


def test_detail_between_patches_keeps_the_targets_scale(ran):
    checked = 0
    for command in ran.named("transfer") + ran.named("mix") + ran.named("blend"):
        target = points(ran.read(command.options["target"]))
        size = diagonal(target)
        result = points(ran.read(command.options["output"]))
        # on the target, with the relief at the target's scale
        assert np.abs(result.min(axis=0) - target.min(axis=0)).max() < 0.2 * size, command
        assert np.abs(result.max(axis=0) - target.max(axis=0)).max() < 0.2 * size, command
        if command.name != "transfer":  # the target's own points, moved by the new detail
            moved = np.linalg.norm(result - target, axis=1)
            assert 1e-4 * size < moved.max() < 0.1 * size, (command, moved.max() / size)
        if command.name == "blend" and command.options["output"].endswith(".vtp"):
            weight = vtk_to_numpy(ran.read(command.options["output"]).GetPointData().GetArray("BlendWeight"))
            assert weight.min() == 0 and weight.max() == 1, command  # the source whole somewhere, the target elsewhere
        checked += 1
    assert checked >= 3


def test_the_loops_figures_are_what_the_readme_says(ran):
    with open(README, encoding="utf-8") as readme:
        text = " ".join(readme.read().split())
    for loops in ran.named("loops"):
        found = dict((name, (int(folded), int(total))) for name, folded, total in
                     re.findall(r"^(\w+) loop: (\d+) of (\d+) faces folded", ran.stdout[id(loops)], re.M))
        assert set(found) == {"polar", "reconstructed", "surface"}, ran.stdout[id(loops)]
        folded, total = found["polar"]
        assert "%s of %s faces folded" % (format(folded, ","), format(total, ",")) in text, found
        assert "%d with the polar loop" % folded in text and found["reconstructed"][0] == 0, found
        assert found["surface"][0] == 0, found
