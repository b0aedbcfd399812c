#!/usr/bin/env bash
# Builds the Debian package from a configured build folder and checks it as a lab would get it:
# its Depends, its contents, and that rollbench-cli runs from a scratch root (dpkg -x).
# usage: check_deb.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "check_deb: $*" >&2; exit 1; }

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1) \
  || { cat "$work/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$work"/out/*.deb 2>/dev/null | head -n 1)
[ -n "$deb" ] || fail "no .deb produced"
echo "package: $(basename "$deb")"

depends=$(dpkg-deb -f "$deb" Depends)
for dep in libqt6core6 libqt6widgets6 libqt6serialport6 libqt6charts6 libqt6sql6-sqlite \
           libqcustomplot2.1-qt6 libfftw3-double3 libpoppler-qt6-3; do
  grep -q "$dep" <<<"$depends" || fail "Depends lacks $dep: $depends"
done

dpkg -x "$deb" "$work/root"
root="$work/root"
for f in usr/bin/rollbench usr/bin/rollbench-cli usr/bin/rollbench-devsim \
         usr/share/applications/rollbench.desktop \
         usr/share/metainfo/io.github.rollbench.RollBench.metainfo.xml \
         usr/share/icons/hicolor/scalable/apps/rollbench.svg \
         usr/share/man/man1/rollbench-cli.1 usr/share/man/man1/rollbench.1 \
         usr/share/doc/rollbench/serial-access.md \
         usr/share/rollbench/data/LMG1903_seapath_roll.csv; do
  [ -e "$root/$f" ] || fail "missing /$f"
done
qm=$(find "$root" -name '*_ru.qm' | head -n 1)
[ -n "$qm" ] || fail "no Russian translation (.qm) installed"
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$root/usr/share/applications/rollbench.desktop" || fail "invalid .desktop"
fi

commands=$(find "$root/usr/libexec" -name 'rollbench-cli-commands' -type f | head -n 1)
[ -n "$commands" ] || fail "rollbench-cli-commands is not installed under /usr/libexec"
# Every command but analyze runs in rollbench-cli-commands, which rollbench-cli finds relative to
# itself.
"$root/usr/bin/rollbench-cli" spectrum --help >/dev/null || fail "rollbench-cli cannot run its commands"
version=$("$root/usr/bin/rollbench-cli" --version) || fail "rollbench-cli --version failed"
grep -q "^rollbench-cli [0-9]" <<<"$version" || fail "unexpected version output: $version"
echo "from the scratch root: $version"
echo "check_deb: ok"
