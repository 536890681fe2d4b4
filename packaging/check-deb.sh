#!/usr/bin/env bash
# Builds the FragMesh .deb, checks what it holds, unpacks it into a scratch root and runs the
# installed programs from there: fragmesh-cli --version and a phantom mesh; the viewer (when
# packaged) under Xvfb in its --screenshots mode, which opens a study, meshes it, saves one PNG
# per view mode and quits.
#   packaging/check-deb.sh [BUILD_DIR]
# BUILD_DIR (default build/pkg) may be an existing build, e.g. build/release after
# scripts/test.sh; a folder with no CMakeCache.txt is configured first (RelWithDebInfo, no tests).
# Exit status 0 when every check passed; the first failed check stops it with status 1.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/pkg}
jobs=${FRAGMESH_JOBS:-2}
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "== configuring $build"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFRAGMESH_BUILD_TESTS=OFF -DFRAGMESH_BUILD_BENCHMARKS=OFF >/dev/null
fi
build=$(cd "$build" && pwd)

fail() { echo "check-deb: FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

step "building the package in $build"
rm -f "$build"/fragmesh_*.deb
cmake --build "$build" -j "$jobs" --target package >"$build/check-deb-build.log" 2>&1 ||
  { tail -30 "$build/check-deb-build.log" >&2; fail "cmake --build --target package (log: $build/check-deb-build.log)"; }
shopt -s nullglob
debs=("$build"/fragmesh_*.deb)
[ ${#debs[@]} -eq 1 ] || fail "expected one fragmesh_*.deb in $build, found ${#debs[@]}"
deb=${debs[0]}
echo "$(basename "$deb"): $(du -h "$deb" | cut -f1)"

step "control"
dpkg-deb -f "$deb" Package Version Architecture Section Maintainer Installed-Size
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
[ -n "$depends" ] || fail "no Depends: dpkg-shlibdeps did not run (CPACK_DEBIAN_PACKAGE_SHLIBDEPS)"
for lib in libinsighttoolkit libvtk9 libopenmesh; do
  grep -q "$lib" <<<"$depends" || fail "Depends names no $lib* package"
done

step "contents"
listing=$(dpkg-deb -c "$deb")
awk '{print $6}' <<<"$listing" | grep -v '/$' | sort
expected=(
  ./usr/bin/fragmesh-cli
  ./usr/share/man/man1/fragmesh-cli.1.gz
  ./usr/share/doc/fragmesh/README.md
  ./usr/share/doc/fragmesh/copyright
  ./usr/share/doc/fragmesh/user-guide.md
  ./usr/share/doc/fragmesh/method.md
  ./usr/share/doc/fragmesh/formats.md
  ./usr/share/doc/fragmesh/architecture.md
)
viewer=no
if grep -q ' \./usr/bin/fragmesh$' <<<"$listing"; then
  viewer=yes
  expected+=(
    ./usr/share/applications/fragmesh.desktop
    ./usr/share/metainfo/org.fragmesh.FragMesh.metainfo.xml
    ./usr/share/mime/packages/fragmesh.xml
    ./usr/share/icons/hicolor/scalable/apps/fragmesh.svg
  )
  for s in 16 22 24 32 48 64 128 256; do expected+=("./usr/share/icons/hicolor/${s}x$s/apps/fragmesh.png"); done
fi
for f in "${expected[@]}"; do
  grep -q " $f\$" <<<"$listing" || fail "$f is not in the package"
done
echo "all ${#expected[@]} expected files present (viewer packaged: $viewer)"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
step "dpkg -x into $scratch/root"
dpkg -x "$deb" "$scratch/root"
cli=$scratch/root/usr/bin/fragmesh-cli
# FragMesh's own libraries are static; the rest are the Debian libraries named in Depends, so
# the installed binary must resolve every library from the system.
if ldd "$cli" | grep -q 'not found'; then ldd "$cli" | grep 'not found' >&2; fail "fragmesh-cli needs libraries that are not installed"; fi

step "fragmesh-cli --version"
version=$("$cli" --version) || fail "fragmesh-cli --version exited with $?"
echo "$version"
pkgver=$(dpkg-deb -f "$deb" Version)
grep -q "^fragmesh-cli $pkgver (git " <<<"$version" || fail "--version does not start with 'fragmesh-cli $pkgver (git ...)'"
for lib in ITK VTK OpenMesh GDCM; do grep -q "^  $lib " <<<"$version" || fail "--version names no $lib version"; done

step "fragmesh-cli mesh phantom:patella (installed binary)"
"$cli" mesh phantom:patella --out "$scratch/out" --report "$scratch/report.json" --quiet ||
  fail "the installed fragmesh-cli could not mesh the patella phantom (exit $?)"
[ -s "$scratch/out/fragment-001-0.stl" ] || fail "no mesh exported"

step "man page"
man_out=$(MANWIDTH=80 man --warnings -l "$scratch/root/usr/share/man/man1/fragmesh-cli.1.gz" 2>&1 >/dev/null) || true
[ -z "$man_out" ] || { echo "$man_out" >&2; fail "man reports warnings"; }
for cmd in info phantom segment contours mesh bench; do
  zcat "$scratch/root/usr/share/man/man1/fragmesh-cli.1.gz" | grep -q "^\.SS $cmd\$" || fail "man page lacks the $cmd section"
done
echo "renders without warnings; every subcommand has a section"

if [ "$viewer" = yes ]; then
  share=$scratch/root/usr/share
  if command -v desktop-file-validate >/dev/null; then
    step "desktop-file-validate"
    desktop-file-validate "$share/applications/fragmesh.desktop" || fail "the desktop entry is invalid"
  fi
  if command -v appstreamcli >/dev/null; then
    step "appstreamcli validate"
    appstreamcli validate --no-net "$share/metainfo/org.fragmesh.FragMesh.metainfo.xml" ||
      fail "the AppStream metainfo is invalid"
  fi
  gui=$scratch/root/usr/bin/fragmesh
  step "viewer"
  if ldd "$gui" | grep -q 'not found'; then ldd "$gui" | grep 'not found' >&2; fail "fragmesh needs libraries that are not installed"; fi
  if ldd "$gui" | grep -q 'libQt5'; then fail "fragmesh loads Qt5 (Debian's VTK Qt module); it must use Qt 6 only"; fi
  command -v xvfb-run >/dev/null || fail "xvfb-run is needed to start the viewer (apt: xvfb xauth)"
  xrun() { QT_QPA_PLATFORM=xcb timeout 300 xvfb-run -a -s '-screen 0 1280x1024x24' "$@"; }
  help=$(xrun "$gui" --help 2>&1) || fail "fragmesh --help failed: $help"
  if grep -q -- '--screenshots' <<<"$help"; then
    xrun "$gui" phantom:patella --screenshots "$scratch/shots" >"$scratch/gui.log" 2>&1 ||
      { cat "$scratch/gui.log" >&2; fail "the viewer's --screenshots run failed"; }
    shots=("$scratch"/shots/*.png)
    [ ${#shots[@]} -gt 0 ] || fail "the viewer's --screenshots run wrote no PNG"
    echo "fragmesh phantom:patella --screenshots: ${#shots[@]} PNGs ($(cd "$scratch/shots" && echo *.png))"
  else
    echo "fragmesh --help lists no smoke mode (--screenshots); the viewer was not started"
  fi
fi
echo "check-deb: OK: $(basename "$deb")"
