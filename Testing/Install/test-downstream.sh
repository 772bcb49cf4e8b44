#!/bin/sh
# A project built on the installed PointDetail (Testing/Install/downstream): configured with
# find_package(PointDetail) from the installed package's directory, built and run in a fresh
# directory.
# usage: test-downstream.sh PACKAGE_DIR   (the install's lib/cmake/pointdetail)
set -eu
package=$1
[ -f "$package/PointDetailConfig.cmake" ] || { echo "test-downstream: no PointDetailConfig.cmake in $package (install first)" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$here/downstream" -B "$work" -DCMAKE_BUILD_TYPE=Release -DPointDetail_DIR="$package" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; echo "test-downstream: find_package(PointDetail) failed" >&2; exit 1; }
cmake --build "$work" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
"$work/downstream"
