#!/usr/bin/env bash
# What README.md promises after setup, checked on the installed PointDetail with a clean
# environment: the tool and the editor on PATH, the Python package in Debian's python3 and in pvpython, the
# plugin file, and, in a new login shell, the plugin known to ParaView by name, in pvpython and
# in the GUI's plugin manager.
set -euo pipefail
clean=(env -i "PATH=/usr/local/bin:/usr/bin:/bin" "HOME=${HOME:-/root}")

"${clean[@]}" pointdetail --help > /dev/null
"${clean[@]}" bash -c 'command -v pointdetail-editor' > /dev/null \
  || { echo "pointdetail-editor is not on PATH" >&2; exit 1; }
plugin=$("${clean[@]}" /usr/bin/python3 -c "import pointdetail; print(pointdetail.paraview_plugin_path())")
[[ -f "$plugin" ]] || { echo "paraview_plugin_path() names a missing file: '$plugin'" >&2; exit 1; }
"${clean[@]}" pvpython -c "import pointdetail; pointdetail.vtkGeometricDetailMapping()" > /dev/null
"${clean[@]}" bash -lc 'pvpython -c "
from paraview.simple import LoadDistributedPlugin
LoadDistributedPlugin(\"PointDetail\", remote=False, ns=globals())
LoadDistributedPlugin(\"ArrowGlyph\", remote=False)
PointPatchSelection
"' > /dev/null 2>&1 || { echo "a login shell's pvpython does not find the PointDetail plugin by name" >&2; exit 1; }
# the GUI (under a private X server) lists it under Tools > Manage Plugins
# (a fresh HOME: the GUI remembers plugins it has seen in its settings there)
listing=$(mktemp)
fresh=$(mktemp -d)
trap 'rm -rf "$listing" "$fresh"' EXIT
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
env -i "PATH=/usr/local/bin:/usr/bin:/bin" "HOME=$fresh" POINTDETAIL_GUI_PLUGINS="$listing" bash -lc \
  "xvfb-run -a paraview --script='$here/gui-plugins.py' --exit" > /dev/null 2>&1 || true
grep -qx PointDetail "$listing" \
  || { echo "ParaView's GUI in a login shell does not list the PointDetail plugin" >&2; exit 1; }
echo "installed PointDetail keeps the README's promises ($plugin)"
