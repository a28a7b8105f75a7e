#!/usr/bin/env bash
# packaging_test.sh SOURCE_DIR OUT_DIR
# Builds the Debian package (packaging/build-deb.sh, lintian included) into
# OUT_DIR/deb, installs it with apt-get, runs the installed tfservo-run on
# the installed Table 1 experiment, checks the result and the installed
# files, then purges the package, on failure too. Any tfservo package
# installed before is replaced, then purged. Exit 77 (skipped) when not root
# or without apt-get / dpkg-buildpackage.
set -euo pipefail
src=$1 out=$2

if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the packaging test installs a package with apt-get: run it as root"
  exit 77
fi
for tool in apt-get dpkg dpkg-buildpackage; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not found"; exit 77; }
done

fail() { echo "FAIL: $*"; exit 1; }

rm -rf "$out/deb" "$out/run"
mkdir -p "$out/deb" "$out/run"
bash "$src/packaging/build-deb.sh" "$out/deb"

version=$(dpkg-parsechangelog -l "$src/packaging/debian/changelog" -S Version)
arch=$(dpkg-architecture -qDEB_HOST_ARCH)
deb=tfservo_${version}_${arch}.deb
test -f "$out/deb/$deb" || fail "no $deb in $out/deb"

echo "--- dpkg-deb --info"
dpkg-deb --info "$out/deb/$deb"
dpkg-deb --contents "$out/deb/$deb" > "$out/deb/contents.txt"
depends=$(dpkg-deb -f "$out/deb/$deb" Depends)
recommends=$(dpkg-deb -f "$out/deb/$deb" Recommends)
if grep -qi visp <<< "$depends"; then fail "ViSP in Depends: $depends"; fi
for p in gnuplot-nox mrpt-apps; do
  grep -q "$p" <<< "$recommends" || fail "$p not in Recommends: $recommends"
done

if dpkg-query -W -f='${Status}' tfservo 2>/dev/null | grep -q "ok installed"; then
  echo "NOTE: tfservo $(dpkg-query -W -f='${Version}' tfservo) was installed: replaced, then purged"
fi
purge() {
  echo "--- apt-get purge -y tfservo"
  DEBIAN_FRONTEND=noninteractive apt-get purge -y tfservo || true
}
trap purge EXIT

echo "--- apt-get install -y ./$deb"
(cd "$out/deb" && DEBIAN_FRONTEND=noninteractive apt-get install -y "./$deb")

dpkg -L tfservo > "$out/deb/installed.txt"
for f in /usr/bin/tfservo-run /usr/bin/tfservo-gantry \
         /usr/share/tfservo/ini/paper/table1_thresholds.ini \
         /usr/share/tfservo/ini/robot/afma6.ini \
         /usr/share/man/man1/tfservo-run.1.gz /usr/share/man/man1/tfservo-gantry.1.gz \
         /usr/share/doc/tfservo/copyright /usr/share/doc/tfservo/changelog.Debian.gz \
         /usr/share/doc/tfservo/docs/images/rawlogviewer.png; do
  grep -qx "$f" "$out/deb/installed.txt" || fail "$f is not in the package"
  test -e "$f" || fail "$f is not installed"
done
# The docs, compressed by dh_compress when larger than 4 KiB.
for f in README.md docs/experiments.md docs/architecture.md docs/inspecting-rawlogs.md; do
  test -e "/usr/share/doc/tfservo/$f" || test -e "/usr/share/doc/tfservo/$f.gz" ||
    fail "/usr/share/doc/tfservo/$f(.gz) is not installed"
done
# A man page for every installed command: its synopsis is the command's
# name then its options, with no build path left in the page.
for exe in $(grep '^/usr/bin/' "$out/deb/installed.txt"); do
  name=$(basename "$exe")
  page=/usr/share/man/man1/$name.1.gz
  grep -qx "$page" "$out/deb/installed.txt" || fail "no man page for $exe"
  # (roff font escapes removed)
  synopsis=$(zcat "$page" | sed -n '/^\.SH SYNOPSIS/{n;n;p;q}' | sed 's/\\f[BIRP]//g; s/\\[,\/]//g')
  [ "$(zcat "$page" | sed -n '/^\.SH SYNOPSIS/{n;p;q}')" = ".B $name" ] ||
    fail "$page: the synopsis does not start with $name"
  case "$synopsis" in
    "["*|"<"*) ;;
    *) fail "$page: synopsis '$synopsis' does not start with an option or argument" ;;
  esac
  if zcat "$page" | grep -E -q 'debian/tmp|man-wrap|/usr/bin/'"$name"' '; then
    fail "$page holds a build path"
  fi
done
if ldd /usr/bin/tfservo-run | grep -i visp; then fail "tfservo-run links ViSP"; fi
# The window module of --gui, where tfservo-run looks for it, every library
# it needs installed through the package's dependencies.
gui_module=$(grep '/tfservo/libtfservo_gui\.so$' "$out/deb/installed.txt") ||
  fail "libtfservo_gui.so is not in the package"
grep -q -a -F "$gui_module" /usr/bin/tfservo-run || fail "tfservo-run does not look for $gui_module"
if ldd "$gui_module" | grep 'not found'; then fail "$gui_module misses libraries"; fi

# From /usr/bin, through PATH, away from the source tree.
cd "$out/run"
[ "$(command -v tfservo-run)" = /usr/bin/tfservo-run ] ||
  fail "tfservo-run on PATH is $(command -v tfservo-run)"
tfservo-run --help > help.txt
tfservo-gantry /usr/share/tfservo/ini/robot/afma6.ini > gantry.txt
grep -q "det J" gantry.txt || fail "tfservo-gantry printed no det J"
echo "--- tfservo-run /usr/share/tfservo/ini/paper/table1_thresholds.ini --out $out/run/t1"
tfservo-run /usr/share/tfservo/ini/paper/table1_thresholds.ini --out "$out/run/t1"
for f in effective.ini trace.csv summary.json table1_thresholds.rawlog table1_thresholds.3Dscene; do
  test -s "$out/run/t1/$f" || fail "no $f in $out/run/t1"
done
grep -q '"status": *"converged"' "$out/run/t1/summary.json" ||
  fail "status is not converged: $(cat "$out/run/t1/summary.json")"

trap - EXIT
purge
if dpkg-query -W -f='${Status}' tfservo 2>/dev/null | grep -q "ok installed"; then
  fail "tfservo still installed after purge"
fi
for f in /usr/bin/tfservo-run /usr/share/tfservo /usr/share/doc/tfservo; do
  test ! -e "$f" || fail "$f left after purge"
done
echo "PASS: $deb ($(du -k "$out/deb/$deb" | cut -f1) KiB) built, installed, run (converged) and purged"
