#!/usr/bin/env bash
# Proves the README's setup on a clean, up-to-date Debian 12, as a new user meets it: a
# `debootstrap --variant=minbase bookworm` root, made once and upgraded to the current Debian 12
# packages on every run, the committed tree (git archive of HEAD) and ../shared copied in afresh,
# and the README's command run inside it with chroot. Needs root, the host's Debian mirror and
# about 5 GB of disk. CI runs it after `./setup.sh test` (.ci/run).
#
#   Testing/Install/check-clean-debian.sh [ROOT] [test|run|prepare]
#   Testing/Install/check-clean-debian.sh test|run|prepare
#
#   ROOT     absolute path of the root; default $POINTDETAIL_CLEAN_ROOT, else
#            /var/tmp/pointdetail-clean-root (outside the checkout: it grows to several GB)
#   test     ./setup.sh test inside, then the README's promises in a login shell (the default)
#   run      ./setup.sh inside, then the same promises
#   prepare  stop once setup.sh's packages are installed: no build, no tests (warms the root
#            without taking the cores); POINTDETAIL_CLEAN_ROOT_PREPARE_ONLY=1 forces this mode
#
# The package mirror is the host's: the enabled Debian 12 (bookworm, -updates, -security) main
# entries of /etc/apt/sources.list and /etc/apt/sources.list.d/*.list, *.sources. The root keeps
# its apt cache and installed packages between runs; the tree, its build, what the previous run
# installed into /usr/local, /tmp and root's caches do not survive. Progress, with timestamps and
# the time of each phase, goes to stderr; a failure names its phase and exits non-zero.
set -euo pipefail

usage() {
  echo "usage: $0 [ROOT] [test|run|prepare]   (ROOT absolute; default \$POINTDETAIL_CLEAN_ROOT or /var/tmp/pointdetail-clean-root)" >&2
  exit 2
}

# --- progress and failure reporting ---
started=$SECONDS
phase_name="" phase_start=$SECONDS
phase_times=()
log() { printf '%s check-clean-debian: %s\n' "$(date '+%F %T')" "$*" >&2; }
die() { log "error: $*"; exit 1; }
duration() { printf '%dm%02ds' $(($1 / 60)) $(($1 % 60)); }
end_phase() {
  if [[ -n $phase_name ]]; then
    local took=$((SECONDS - phase_start))
    phase_times+=("$(duration "$took")  $phase_name")
    log "done:  $phase_name ($(duration "$took"))"
  fi
  phase_name=""
}
phase() {
  end_phase
  phase_name=$1 phase_start=$SECONDS
  log "start: $phase_name"
}

# --- arguments ---
modes='^(test|run|prepare)$'
# a lone mode word is the mode (ROOT must be absolute, so it cannot be a root)
if (($# == 1)) && [[ $1 =~ $modes ]]; then set -- "" "$1"; fi
(($# <= 2)) || usage
root=${1:-${POINTDETAIL_CLEAN_ROOT:-/var/tmp/pointdetail-clean-root}}
mode=${2:-test}
[[ $mode =~ $modes ]] || usage
if [[ ${POINTDETAIL_CLEAN_ROOT_PREPARE_ONLY:-0} == 1 ]]; then mode=prepare; fi
root=${root%/}
# the home of the root user inside the root (where the tests run), read off its own passwd
root_home=/root
if [[ -r $root/etc/passwd ]]; then
  root_home=$(awk -F: '$1 == "root" { print $6 }' "$root/etc/passwd")
  root_home=${root_home:-/root}
fi
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
shared=$(cd "$repo/.." && pwd)/shared
[[ $root == /?* ]] || die "ROOT must be an absolute path other than /, not '$root'"
case $root/ in "$repo"/*) die "ROOT $root is inside the checkout; choose a place outside it" ;; esac
[[ $(id -u) -eq 0 ]] || die "run as root (debootstrap, mount and chroot need it)"
[[ -d $shared ]] || die "no $shared beside the checkout (the tests read its data)"
command -v git >/dev/null || die "git is needed on the host (git archive of HEAD)"
log "root $root, mode $mode, tree $(git -C "$repo" rev-parse --short HEAD) (HEAD)"
if [[ -n $(git -C "$repo" status --porcelain --untracked-files=no) ]]; then
  log "note: the work tree has uncommitted changes; only HEAD is checked"
fi

# one run per root at a time: a second would delete the tree the first is building
mkdir -p "$(dirname "$root")"
exec 9>"$root.lock"
flock -n 9 || die "another run holds $root.lock"

# --- the host's Debian sources ---
# Prints "URI SUITE SIGNED-BY" (SIGNED-BY "-" when absent) for every enabled binary entry with
# component main, from one-line (.list) and deb822 (.sources) files alike.
host_sources() {
  local f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [[ -f $f ]] || continue
    awk '
      { sub(/#.*/, "") }                      # a disabled entry is a commented one
      $1 != "deb" { next }
      {
        i = 2; signed = "-"
        if ($2 ~ /^\[/) {                     # [ option=value ... ]
          for (; i <= NF; i++) {
            t = $i; gsub(/[][]/, "", t)
            if (t ~ /^signed-by=/) { signed = t; sub(/^[^=]*=/, "", signed) }
            if ($i ~ /\]$/) { i++; break }
          }
        }
        main = 0
        for (j = i + 2; j <= NF; j++) if ($j == "main") main = 1
        if (main && $(i + 1) != "") print $i, $(i + 1), signed
      }' "$f"
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -f $f ]] || continue
    awk '
      function flush(  nu, ns, u, s, us, ss) {
        if (v["types"] ~ /(^| )deb( |$)/ && tolower(v["enabled"]) !~ /^(no|false|off|without|disable|0)$/ && (" " v["components"] " ") ~ / main /) {
          nu = split(v["uris"], us, " "); ns = split(v["suites"], ss, " ")
          for (u = 1; u <= nu; u++) for (s = 1; s <= ns; s++)
            print us[u], ss[s], (v["signed-by"] == "" ? "-" : v["signed-by"])
        }
        delete v; key = ""
      }
      /^#/ { next }
      /^[ \t]*$/ { flush(); next }
      /^[ \t]/ {                              # a folded field goes on; a key block in Signed-By
        if (key == "signed-by") { v[key] = "embedded"; next }
        val = $0; gsub(/^[ \t]+|[ \t]+$/, "", val); gsub(/[ \t]+/, " ", val)
        if (key != "") v[key] = v[key] " " val
        next
      }
      {
        key = tolower(substr($0, 1, index($0, ":") - 1))
        val = substr($0, index($0, ":") + 1); gsub(/^[ \t]+|[ \t]+$/, "", val); gsub(/[ \t]+/, " ", val)
        v[key] = val
      }
      END { flush() }' "$f"
  done
}

# Prints "URI SUITE" for the entries that are Debian 12's own: suite bookworm, -updates or
# -security; a third-party archive (its own keyring, or a Release whose origin is not Debian in the
# host's apt lists) is left out even when it calls its suite bookworm.
debian_sources() {
  local uri suite signed release
  while read -r uri suite signed; do
    uri=${uri%/}
    case $suite in bookworm | bookworm-updates | bookworm-security) ;; *) continue ;; esac
    [[ $uri =~ ^https?:// ]] || continue
    case $signed in - | */debian-archive-*.gpg) ;; *) continue ;; esac
    # apt names its copy of a Release after the URI: scheme dropped, slashes as underscores
    release=/var/lib/apt/lists/$(tr / _ <<<"${uri#*://}")_dists_${suite}_InRelease
    [[ -f $release ]] || release=${release%InRelease}Release
    if [[ -f $release ]]; then
      grep -qx 'Origin: Debian' "$release" || continue
    else
      [[ $uri =~ /debian(-security)?$ ]] || continue
    fi
    echo "$uri $suite"
  done < <(host_sources) | awk '!seen[$0]++'
}

entries=$(debian_sources)
mirror=$(awk '$2 == "bookworm" { print $1; exit }' <<<"$entries")
[[ -n $mirror ]] || die "the host's apt sources (/etc/apt/sources.list, /etc/apt/sources.list.d/*.list and *.sources) have no enabled Debian 12 'bookworm' main entry to take the mirror from"
log "Debian mirror from the host's apt sources: $mirror"
if ! awk '$2 == "bookworm-security" { found = 1 } END { exit !found }' <<<"$entries"; then
  log "warning: the host has no bookworm-security entry; the root will lack the security updates"
fi

# --- the root's state ---
mounted=()
unmount_all() {
  local k
  for ((k = ${#mounted[@]} - 1; k >= 0; k--)); do
    umount -l "${mounted[k]}" || log "warning: could not unmount ${mounted[k]}"
  done
  mounted=()
}
# a process started inside the root and still running (a server a test left behind) would keep
# the root's mounts busy; they are all ours, since the lock keeps other runs out
stop_root_processes() {
  local p
  for p in /proc/[0-9]*; do
    if [[ $(readlink "$p/root" 2>/dev/null) == "$1" ]]; then kill -TERM "${p#/proc/}" 2>/dev/null || true; fi
  done
}
# mounts left by a run that was killed outright; deleting anything through them would reach the host
unmount_stale() {
  local m
  awk -v r="$1" '$2 == r || index($2, r "/") == 1 { print $2 }' /proc/self/mounts | sort -r |
    while read -r m; do
      log "unmounting $m, left by an earlier run"
      umount -l "$m"
    done
}
on_exit() {
  local status=$?
  stop_root_processes "$root"
  unmount_all
  if ((status != 0)); then
    log "FAILED (exit $status) during: ${phase_name:-the checks before the first phase}, after $(duration $((SECONDS - started)))"
  fi
}
trap on_exit EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

in_root() {
  # what root's login on a Debian machine has on PATH, and nothing of this shell's environment
  chroot "$root" /usr/bin/env -i HOME="$root_home" PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$@"
}
apt_in_root() {
  # never a question: keep changed configuration files, take the package's default otherwise
  in_root DEBIAN_FRONTEND=noninteractive apt-get -q -o Dpkg::Use-Pty=0 -o Acquire::Retries=3 \
    -o Dpkg::Options::=--force-confdef -o Dpkg::Options::=--force-confold "$@"
}

pkg_version() {
  # shellcheck disable=SC2016 # dpkg-query's own ${Version}
  in_root dpkg-query -W -f='${Version}' "$1" 2>/dev/null || echo "not installed"
}

mount_root() {
  local fs
  for fs in proc sys dev dev/pts; do
    mkdir -p "$root/$fs"
    mount --bind "/$fs" "$root/$fs"
    mounted+=("$root/$fs")
    # nothing mounted or unmounted below the root may propagate back to the host's tree
    mount --make-rslave "$root/$fs"
  done
  # /dev/shm is a file system of its own on a real machine (Open MPI's shared memory lives there)
  mount -t tmpfs -o nosuid,nodev,mode=1777 tmpfs "$root/dev/shm"
  mounted+=("$root/dev/shm")
}

# what debootstrap leaves out and a real machine has: its sources, a name, localhost, a resolver
configure_root() {
  local name short
  rm -f "$root/etc/apt/sources.list"
  awk '{
      if ($1 in suites) suites[$1] = suites[$1] " " $2
      else { order[++n] = $1; suites[$1] = $2 }
    }
    END {
      print "# the host'"'"'s Debian 12 entries, written by Testing/Install/check-clean-debian.sh"
      for (k = 1; k <= n; k++)
        printf "\nTypes: deb\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n", order[k], suites[order[k]]
    }' <<<"$entries" >"$root/etc/apt/sources.list.d/debian.sources"
  name=$(cat /proc/sys/kernel/hostname)
  short=${name%%.*}
  if [[ $short == "$name" ]]; then short=""; else short=" $short"; fi
  printf '127.0.0.1\tlocalhost\n127.0.1.1\t%s%s\n\n::1\tlocalhost ip6-localhost ip6-loopback\nff02::1\tip6-allnodes\nff02::2\tip6-allrouters\n' \
    "$name" "$short" >"$root/etc/hosts"
  echo "$name" >"$root/etc/hostname"
  rm -f "$root/etc/resolv.conf"
  cp -L /etc/resolv.conf "$root/etc/resolv.conf"
  # a package's service started in a chroot would outlive the run
  printf '#!/bin/sh\n# no services in the PointDetail check root\nexit 101\n' >"$root/usr/sbin/policy-rc.d"
  chmod 755 "$root/usr/sbin/policy-rc.d"
  # the downloaded .debs stay in /var/cache/apt/archives, so a re-run fetches nothing twice
  echo 'APT::Keep-Downloaded-Packages "true";' >"$root/etc/apt/apt.conf.d/90pointdetail-keep-cache"
}

# --- the root, made when absent ---
made=.pointdetail-clean-root
partial=$root.partial
unmount_stale "$root"
unmount_stale "$partial"
if [[ ! -e $root/$made ]]; then
  if [[ -e $partial ]]; then
    [[ -e $partial/$made-partial ]] || die "$partial exists and was not made by this script: remove it"
    log "removing $partial, an interrupted debootstrap"
    rm -rf --one-file-system "$partial"
  fi
  status_file=$root/var/lib/dpkg/status
  if [[ -f $status_file ]] && grep -A1 -x 'Package: apt' "$status_file" | grep -qx 'Status: install ok installed'; then
    # a complete root made by an earlier version of this script, which left no mark
    touch "$root/$made"
  elif [[ -e $root && -n $(ls -A "$root") ]]; then
    die "$root exists, is not empty and is not a root made by this script: remove it or choose another ROOT"
  else
    phase "debootstrap --variant=minbase bookworm"
    command -v debootstrap >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -q debootstrap
    mkdir -p "$partial"
    touch "$partial/$made-partial"
    # into a side directory first: an interrupted debootstrap never looks like a finished root
    debootstrap --variant=minbase bookworm "$partial" "$mirror"
    rm -f "$partial/$made-partial"
    touch "$partial/$made"
    rmdir "$root" 2>/dev/null || true
    mv "$partial" "$root"
  fi
fi

phase "configure the root and mount /proc, /sys, /dev"
configure_root
mount_root

phase "upgrade to the current Debian 12 packages"
apt_in_root update
plan=$(apt_in_root -s upgrade)
upgrades=$(awk '/^Inst / { printf " %s", $2 }' <<<"$plan")
log "to upgrade:${upgrades:- nothing}"
# apt-get upgrade installs no new package; what needs one stays behind, and should be seen
held=$(sed -n 's/.* and \([0-9]*\) not upgraded\./\1/p' <<<"$plan")
if [[ ${held:-0} != 0 ]]; then log "warning: $held packages kept back (they need new dependencies)"; fi
apt_in_root -y upgrade

phase "install git and ca-certificates (a new user has cloned the tree)"
apt_in_root -y install --no-install-recommends git ca-certificates

phase "copy the tree (git archive of HEAD) and ../shared in afresh"
inside=$root/srv/pointdetail
# what the previous run installed would otherwise hide a file this tree no longer installs
manifest=$inside/main/build/install_manifest.txt
if [[ -f $manifest ]]; then
  while IFS= read -r f; do
    if [[ $f == /usr/local/* ]]; then rm -f -- "$root$f"; fi
  done <"$manifest"
fi
rm -rf --one-file-system "$inside/main" "$inside/shared"
mkdir -p "$inside"
git -C "$repo" archive --format=tar --prefix=main/ HEAD | tar -x -C "$inside"
# (-L: ../shared may be a link to the data, which the root cannot see)
cp -aL "$shared" "$inside/shared"
# a machine starts with an empty /tmp, and a new user with no ParaView settings or caches
find "$root/tmp" -xdev -mindepth 1 -delete
rm -rf --one-file-system "$root$root_home/.cache" "$root$root_home/.config" "$root$root_home/.local"

if [[ $mode == prepare ]]; then
  phase "install setup.sh's packages (prepare: no build, no tests)"
  # setup.sh's own list, so the two never disagree
  mapfile -t packages < <(bash -c 'eval "$(sed -n "/^packages=(/,/^)/p" "$1")"; printf "%s\n" "${packages[@]}"' _ "$inside/main/setup.sh")
  ((${#packages[@]} > 0)) || die "found no packages=( ... ) list in setup.sh"
  apt_in_root -y install --no-install-recommends "${packages[@]}"
else
  phase "./setup.sh $mode inside the root"
  # shellcheck disable=SC2016 # $1 belongs to the shell inside the root
  in_root /bin/bash -c 'cd /srv/pointdetail/main && ./setup.sh "$1"' _ "$mode"

  phase "the README's promises in a login shell"
  in_root /bin/bash -lec '
    pointdetail --help >/dev/null
    /usr/bin/python3 -c "import pointdetail; print(pointdetail.paraview_plugin_path())"
    pvpython -c "import pointdetail"
    pvpython -c "from paraview.simple import LoadDistributedPlugin; LoadDistributedPlugin(\"PointDetail\", remote=False)"'
fi
end_phase

log "libexpat1 in the root: $(pkg_version libexpat1), libexpat1-dev: $(pkg_version libexpat1-dev)"
log "times:"
for t in "${phase_times[@]}"; do log "  $t"; done
log "  $(duration $((SECONDS - started)))  in all; the root holds $(du -sxh "$root" | cut -f1)"
log "clean Debian 12 root: $mode passed"
