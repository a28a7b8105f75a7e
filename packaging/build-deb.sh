#!/usr/bin/env bash
# Builds the Debian package of this source tree:
#   packaging/build-deb.sh [OUTDIR]     (default OUTDIR: build-deb/)
# OUTDIR receives tfservo_<version>_<arch>.deb (the commands and their
# shared files), libtfservo-dev_<version>_<arch>.deb (static libraries,
# headers, CMake package, examples) and python3-tfservo_<version>_<arch>.deb
# (the Python module and its examples), plus the -dbgsym packages, .buildinfo and
# .changes, and lintian.txt, lintian's report on them. Fails if lintian
# reports an error.
#
# The build runs in a temporary copy of the source (the files git knows, or,
# outside git, everything but the build folders), with packaging/debian/
# copied to debian/ at its top, so that the tree stays clean and the package
# is built from exactly what a clone holds.
set -euo pipefail

src=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$src/build-deb}" && cd "${1:-$src/build-deb}" && pwd)
jobs=${JOBS:-2}

version=$(dpkg-parsechangelog -l "$src/packaging/debian/changelog" -S Version)
upstream=${version%-*}
cmake_version=$(sed -n 's/^project(tfservo VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
if [ "$upstream" != "$cmake_version" ]; then
  echo "build-deb: packaging/debian/changelog says $upstream, CMakeLists.txt $cmake_version" >&2
  exit 1
fi
arch=$(dpkg-architecture -qDEB_HOST_ARCH)

work=$(mktemp -d "${TMPDIR:-/tmp}/tfservo-deb.XXXXXX")
trap 'rm -rf "$work"' EXIT
tree=$work/tfservo-$upstream
mkdir -p "$tree"
if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  # Tracked and new (not ignored) files, as they are in the working tree.
  (cd "$src" && git ls-files -z --cached --others --exclude-standard |
     while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
     tar --null -T - -cf -) | tar -xf - -C "$tree"
else
  tar -C "$src" --exclude=./build --exclude='./build-*' --exclude=./out \
    --exclude='./obj-*' -cf - . | tar -xf - -C "$tree"
fi
rm -rf "$tree/debian"
cp -a "$tree/packaging/debian" "$tree/debian"

echo "build-deb: building tfservo $version ($arch) in $tree"
(cd "$tree" && DEB_BUILD_OPTIONS="parallel=$jobs ${DEB_BUILD_OPTIONS:-}" \
   dpkg-buildpackage -b -us -uc)

changes=tfservo_${version}_${arch}.changes
for f in "$work"/*_"${version}"_*; do cp "$f" "$out/"; done

echo "build-deb: lintian $changes"
status=0
(cd "$out" && lintian --info --display-info --pedantic "$changes") > "$out/lintian.txt" 2>&1 || status=$?
cat "$out/lintian.txt"
if grep -q '^E: ' "$out/lintian.txt" || [ "$status" -ne 0 ]; then
  echo "build-deb: lintian reports errors (exit status $status)" >&2
  exit 1
fi
for deb in tfservo libtfservo-dev python3-tfservo; do
  deb=${deb}_${version}_${arch}.deb
  echo "build-deb: $out/$deb ($(du -k "$out/$deb" | cut -f1) KiB)"
done
