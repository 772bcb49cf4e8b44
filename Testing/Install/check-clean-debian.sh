#!/usr/bin/env bash
# Proves the README's setup on a clean Debian 12: a `debootstrap --variant=minbase bookworm`
# root with nothing but git added, the checkout (and ../shared beside it) copied in, then the
# README's test command run inside it with chroot. Needs root and a few GB of disk.
#
#   Testing/Install/check-clean-debian.sh [ROOT_DIR] [run|test]
set -euo pipefail

root=${1:-/var/tmp/pointdetail-clean-root}
mode=${2:-test}
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
shared="$repo/../shared"
if [[ $(id -u) -ne 0 ]]; then
  echo "run as root (debootstrap and chroot need it)" >&2
  exit 2
fi
command -v debootstrap >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap

if [[ ! -x "$root/usr/bin/apt-get" ]]; then
  debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian
fi
# the host's package sources (mirrors, security) for apt inside the root
if [[ -f /etc/apt/sources.list.d/debian.sources ]]; then
  cp /etc/apt/sources.list.d/debian.sources "$root/etc/apt/sources.list.d/"
fi
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true

mounted=()
cleanup() {
  for ((k = ${#mounted[@]} - 1; k >= 0; k--)); do umount -l "${mounted[k]}" 2>/dev/null || true; done
}
trap cleanup EXIT
for fs in proc sys dev dev/pts; do
  mkdir -p "$root/$fs"
  mount --bind "/$fs" "$root/$fs"
  mounted+=("$root/$fs")
done

# a fresh copy of the committed tree, as CI gets it, and the shared data beside it
inside=srv/pointdetail
rm -rf "${root:?}/$inside/main" "${root:?}/$inside/shared"
mkdir -p "$root/$inside"
git -C "$repo" archive --format=tar --prefix=main/ HEAD | tar -x -C "$root/$inside"
cp -r "$shared" "$root/$inside/shared"

chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin /bin/bash -c "
  set -e
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
  cd /$inside/main
  ./setup.sh $mode
  # the promises of the README, in a login shell with no environment of ours
  bash -lc 'pointdetail --help >/dev/null && /usr/bin/python3 -c \"import pointdetail; print(pointdetail.paraview_plugin_path())\" && pvpython -c \"import pointdetail\" && pvpython -c \"from paraview.simple import LoadDistributedPlugin; LoadDistributedPlugin(\\\"PointDetail\\\", remote=False)\"'
"
echo "clean Debian 12 root: setup.sh $mode passed"
