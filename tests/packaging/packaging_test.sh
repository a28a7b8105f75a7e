#!/usr/bin/env bash
# packaging_test.sh SOURCE_DIR OUT_DIR
# Builds the Debian packages (packaging/build-deb.sh, lintian included) into
# OUT_DIR/deb, installs tfservo, libtfservo-dev and python3-tfservo with apt-get, runs the
# installed commands on the installed experiments (tfservo-run, -gantry,
# -plot with the installed gnuplot templates, -target, the bash completion),
# builds and runs the installed examples from a copy outside the source tree
# against the installed CMake package, imports the installed Python module
# from outside the source tree and runs its examples, checks the installed
# files, then purges the packages, on failure too. Any tfservo package installed before
# is replaced, then purged. Exit 77 (skipped) when not root or without
# apt-get / dpkg-buildpackage.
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

rm -rf "$out/deb" "$out/run" "$out/examples"
mkdir -p "$out/deb" "$out/run"
bash "$src/packaging/build-deb.sh" "$out/deb"

version=$(dpkg-parsechangelog -l "$src/packaging/debian/changelog" -S Version)
arch=$(dpkg-architecture -qDEB_HOST_ARCH)
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
deb=tfservo_${version}_${arch}.deb
dev=libtfservo-dev_${version}_${arch}.deb
py=python3-tfservo_${version}_${arch}.deb
for f in "$deb" "$dev" "$py"; do
  test -f "$out/deb/$f" || fail "no $f in $out/deb"
  echo "--- dpkg-deb --info $f"
  dpkg-deb --info "$out/deb/$f"
done
dpkg-deb --contents "$out/deb/$deb" > "$out/deb/contents.txt"
dpkg-deb --contents "$out/deb/$dev" > "$out/deb/contents-dev.txt"
depends=$(dpkg-deb -f "$out/deb/$deb" Depends)
recommends=$(dpkg-deb -f "$out/deb/$deb" Recommends)
dev_depends=$(dpkg-deb -f "$out/deb/$dev" Depends)
py_depends=$(dpkg-deb -f "$out/deb/$py" Depends)
for p in python3-numpy "python3 (" "tfservo (= $version)"; do
  grep -qF "$p" <<< "$py_depends" || fail "$p not in python3-tfservo's Depends: $py_depends"
done
if grep -qi visp <<< "$depends $dev_depends"; then fail "ViSP in Depends: $depends / $dev_depends"; fi
for p in gnuplot-nox mrpt-apps; do
  grep -q "$p" <<< "$recommends" || fail "$p not in Recommends: $recommends"
done
# The -dev package brings what its CMake package finds.
for p in libeigen3-dev libmrpt-config-dev libsimbody-dev liburdfdom-dev libopencv-dev libapriltag-dev; do
  grep -q "$p" <<< "$dev_depends" || fail "$p not in libtfservo-dev's Depends: $dev_depends"
done

for p in tfservo libtfservo-dev python3-tfservo; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed"; then
    echo "NOTE: $p $(dpkg-query -W -f='${Version}' "$p") was installed: replaced, then purged"
  fi
done
purge() {
  echo "--- apt-get purge -y tfservo libtfservo-dev python3-tfservo"
  DEBIAN_FRONTEND=noninteractive apt-get purge -y tfservo libtfservo-dev python3-tfservo || true
}
trap purge EXIT

echo "--- apt-get install -y ./$deb ./$dev ./$py"
(cd "$out/deb" && DEBIAN_FRONTEND=noninteractive apt-get install -y "./$deb" "./$dev" "./$py")

dpkg -L tfservo > "$out/deb/installed.txt"
dpkg -L libtfservo-dev > "$out/deb/installed-dev.txt"
for f in /usr/bin/tfservo-run /usr/bin/tfservo-gantry /usr/bin/tfservo-target \
         /usr/share/tfservo/ini/paper/table1_thresholds.ini \
         /usr/share/tfservo/ini/robot/afma6.ini \
         /usr/share/tfservo/gnuplot/page.gp /usr/share/tfservo/gnuplot/joints.gp \
         /usr/share/tfservo/report/report.js /usr/share/tfservo/report/report.css \
         /usr/share/bash-completion/completions/tfservo \
         /usr/share/bash-completion/completions/tfservo-run \
         /usr/share/man/man1/tfservo-run.1.gz /usr/share/man/man1/tfservo-gantry.1.gz \
         /usr/share/man/man1/tfservo-target.1.gz \
         /usr/share/doc/tfservo/copyright /usr/share/doc/tfservo/changelog.Debian.gz \
         /usr/share/doc/tfservo/docs/images/rawlogviewer.png; do
  grep -qx "$f" "$out/deb/installed.txt" || fail "$f is not in the package"
  test -e "$f" || fail "$f is not installed"
done
for f in /usr/include/tfservo/control/TaskFunctionController.h \
         /usr/include/tfservo/experiment/Experiment.h /usr/include/tfservo/render/Scene.h \
         /usr/include/tfservo/cli/App.h /usr/include/tfservo/core/version.h \
         "/usr/lib/$multiarch/libtfservo_control.a" "/usr/lib/$multiarch/libtfservo_experiment.a" \
         "/usr/lib/$multiarch/libtfservo_cli.a" \
         "/usr/lib/$multiarch/cmake/tfservo/tfservoConfig.cmake" \
         "/usr/lib/$multiarch/cmake/tfservo/tfservoConfigVersion.cmake" \
         /usr/share/doc/libtfservo-dev/examples/own-robot/main.cpp \
         /usr/share/doc/libtfservo-dev/examples/run-experiment/CMakeLists.txt \
         /usr/share/doc/libtfservo-dev/copyright; do
  grep -qx "$f" "$out/deb/installed-dev.txt" || fail "$f is not in libtfservo-dev"
  test -e "$f" || fail "$f is not installed"
done
# Nothing test-only is installed, and TCLAP stays private to the commands:
# no installed header includes it and no exported target carries its path.
if grep -rlE 'TestHooks|TFSERVO_TEST' /usr/include/tfservo; then fail "a test-only header is installed"; fi
if grep -rli tclap /usr/include/tfservo "/usr/lib/$multiarch/cmake/tfservo"; then
  fail "an installed header or the CMake package names TCLAP"
fi
grep -q "$(sed -n 's/^tfservo (\([0-9.]*\)-.*/\1/p;q' "$src/packaging/debian/changelog")" /usr/include/tfservo/core/version.h ||
  fail "tfservo/core/version.h is not the package's version"
# C++17 travels with the targets (the examples do not set a standard).
for module in core control experiment; do
  grep -q cxx_std_17 "/usr/lib/$multiarch/cmake/tfservo/tfservo-targets-$module.cmake" ||
    fail "tfservo::$module does not carry cxx_std_17"
done
# Every command completes in bash, from its own installed completion file.
for exe in $(grep '^/usr/bin/' "$out/deb/installed.txt"); do
  name=$(basename "$exe")
  test -e "/usr/share/bash-completion/completions/$name" || fail "no bash completion for $name"
  got=$(bash -c 'source "$1"; COMP_WORDS=("$2" --he); COMP_CWORD=1; _tfservo; echo "${COMPREPLY[*]}"' \
    _ "/usr/share/bash-completion/completions/$name" "$name")
  [ "$got" = --help ] || fail "bash completion of '$name --he' gives '$got'"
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
# The figures, from the installed gnuplot templates.
if command -v gnuplot >/dev/null; then
  tfservo-plot "$out/run/t1" > plot.txt
  test -s "$out/run/t1/plots/joints.png" || fail "tfservo-plot drew no joints.png"
fi
# The printable target of the installed experiment, by its path under ini/.
tfservo-target --from paper/table1_thresholds.ini -o "$out/run/target" > target.txt
for f in target.svg target.pdf; do
  test -s "$out/run/$f" || fail "tfservo-target wrote no $f"
done

# A shipped campaign by its path under ini/: its reports, report.html with
# the installed page's script and style written into it.
echo "--- tfservo-campaign campaigns/methods.ini --out $out/run/methods"
tfservo-campaign campaigns/methods.ini --out "$out/run/methods" --quiet
grep -q '"use strict"' "$out/run/methods/report.html" || fail "report.html has no script"
[ "$(grep -o '<figure' "$out/run/methods/report.html" | wc -l)" -ge 3 ] || fail "report.html lacks its figures"

# The installed examples, copied away from the source tree, built against
# the installed CMake package (found in /usr, no tfservo_DIR) and run.
cp -r /usr/share/doc/libtfservo-dev/examples "$out/examples"
for example in own-robot run-experiment; do
  echo "--- example $example against the installed libtfservo-dev"
  cmake -S "$out/examples/$example" -B "$out/examples/$example/build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$out/examples/$example/build" -j2
done
(cd "$out/run" && "$out/examples/own-robot/build/own-robot") > own-robot.txt ||
  fail "own-robot did not centre the point within the limits: $(cat own-robot.txt)"
tail -n 2 own-robot.txt
(cd "$out/run" && "$out/examples/run-experiment/build/run-experiment") > run-experiment.txt ||
  fail "run-experiment failed: $(cat run-experiment.txt)"
cat run-experiment.txt
grep -q "table1_thresholds: converged" run-experiment.txt || fail "run-experiment did not converge"

# The Python module, imported from outside the source tree by Debian's
# python3 (no PYTHONPATH): the installed one, finding the installed shared
# files; then its installed examples, copied away and run.
dpkg -L python3-tfservo > "$out/deb/installed-py.txt"
grep -q '^/usr/lib/python3/dist-packages/tfservo/_tfservo\.cpython-.*\.so$' "$out/deb/installed-py.txt" ||
  fail "no extension module in python3-tfservo"
(cd "$out/run" && env -u PYTHONPATH -u TFSERVO_SHARE_DIR /usr/bin/python3 -c "
import tfservo
assert tfservo.__file__.startswith('/usr/lib/python3/dist-packages/tfservo/'), tfservo.__file__
assert tfservo.share_dir == '/usr/share/tfservo', tfservo.share_dir
r = tfservo.run('paper/table1_thresholds.ini', set={'features.source': 'projection'})
assert r.status == 'converged', r.summary
print('import tfservo: %s, %s after %d frames' % (tfservo.__version__, r.status, r.summary['frames']))
") > python.txt || fail "import tfservo failed: $(cat python.txt)"
cat python.txt
rm -rf "$out/pyexamples"
cp -r /usr/share/doc/python3-tfservo/examples "$out/pyexamples"
(cd "$out/pyexamples" && env -u PYTHONPATH MPLBACKEND=Agg /usr/bin/python3 compare_strategies.py --count 20 --out cmp &&
   env -u PYTHONPATH MPLBACKEND=Agg /usr/bin/python3 custom_loop.py --out loop) > pyexamples.txt ||
  fail "the Python examples failed: $(cat pyexamples.txt)"
for f in cmp/success_rate.png loop/error.png; do
  test -s "$out/pyexamples/$f" || fail "the Python examples wrote no $f"
done

trap - EXIT
purge
for p in tfservo libtfservo-dev python3-tfservo; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed"; then
    fail "$p still installed after purge"
  fi
done
for f in /usr/bin/tfservo-run /usr/share/tfservo /usr/share/doc/tfservo /usr/include/tfservo \
         "/usr/lib/$multiarch/cmake/tfservo" /usr/share/bash-completion/completions/tfservo \
         /usr/lib/python3/dist-packages/tfservo; do
  test ! -e "$f" || fail "$f left after purge"
done
echo "PASS: $deb ($(du -k "$out/deb/$deb" | cut -f1) KiB), $dev ($(du -k "$out/deb/$dev" | cut -f1) KiB) and $py ($(du -k "$out/deb/$py" | cut -f1) KiB) built, installed, run (converged), examples built and run against them, purged"
