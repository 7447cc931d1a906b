#!/usr/bin/env bash
# CI packaging stage: installs an already-built Meson build dir into a fresh
# staging tree (meson install --destdir), checks that nothing unexpected is
# installed, then builds and runs the consumers of tests/packaging against
# that tree only:
#   cmake       find_package(ccsmooth CONFIG) with CMAKE_PREFIX_PATH into
#               the staged prefix: ccsmooth::ccsmooth (shared),
#               ccsmooth::ccsmooth_static and, when libccsmooth_cl is
#               installed, ccsmooth::ccsmooth_cl (as a required component)
#   pkg-config  `pkg-config --cflags --libs ccsmooth` / `ccsmooth_cl`, with
#               PKG_CONFIG_SYSROOT_DIR (pkgconf's --define-prefix gets the
#               prefix wrong under a multiarch libdir such as
#               lib/x86_64-linux-gnu); again with --static against a copy of
#               the tree without the shared library, to check the link order
#               of the static archives
# Usage: tools/ci-packaging.sh BUILD_DIR
# Environment: MESON (default "python3 -m mesonbuild.mesonmain"), CC, CMAKE
# (default cmake), PKG_CONFIG (default pkg-config), MAKE (default make).
# Needs cmake, pkg-config (pkgconf), GNU make and a C compiler.
set -eu
if [ $# -ne 1 ]; then
    echo "usage: $0 BUILD_DIR" >&2
    exit 2
fi
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
MESON=${MESON:-python3 -m mesonbuild.mesonmain}
CMAKE=${CMAKE:-cmake}
PKG_CONFIG=${PKG_CONFIG:-pkg-config}
MAKE=${MAKE:-make}
export PKG_CONFIG

tmp=$(mktemp -d)
# Kept on failure for inspection.
trap 'rc=$?; if [ $rc -eq 0 ]; then rm -rf "$tmp"; else echo "packaging: FAILED (files in $tmp)" >&2; fi' EXIT

dest=$tmp/destdir
# $MESON is a command line: word splitting is wanted.
# shellcheck disable=SC2086
$MESON install -C "$build" --destdir "$dest" --quiet >"$tmp/install.log" 2>&1 \
    || { cat "$tmp/install.log" >&2; exit 1; }

pc=$(find "$dest" -path '*/pkgconfig/ccsmooth.pc' | head -n 1)
[ -n "$pc" ] || { echo "packaging: no ccsmooth.pc installed" >&2; exit 1; }
pcdir=$(dirname "$pc")
libdir=$(dirname "$pcdir")
prefix=$(sed -n 's/^prefix=//p' "$pc")
version=$(sed -n 's/^Version: *//p' "$pc")
root=$dest$prefix
have_cl=0
[ -f "$pcdir/ccsmooth_cl.pc" ] && have_cl=1

# The installed tree, relative to the prefix; anything else fails.
echo "packaging: installed under $prefix:"
(cd "$root" && find . \( -type f -o -type l \) | sed 's|^\./||' | LC_ALL=C sort) >"$tmp/tree"
sed 's/^/  /' "$tmp/tree"
[ -z "$(cd "$dest" && find . \( -type f -o -type l \) | grep -v "^\.$prefix/" || true)" ] \
    || { echo "packaging: files installed outside the prefix" >&2; exit 1; }
rel_libdir=${libdir#"$root"/}
unexpected=0
while IFS= read -r f; do
    case $f in
        bin/ccsmooth | include/ccsmooth.h | include/ccsmooth_cl.h) ;;
        "$rel_libdir"/libccsmooth.a | "$rel_libdir"/libccsmooth_cl.a | "$rel_libdir"/libccsmooth.so*) ;;
        "$rel_libdir"/pkgconfig/ccsmooth.pc | "$rel_libdir"/pkgconfig/ccsmooth_cl.pc) ;;
        "$rel_libdir"/cmake/ccsmooth/ccsmoothConfig.cmake | "$rel_libdir"/cmake/ccsmooth/ccsmoothConfigVersion.cmake) ;;
        *) echo "packaging: unexpected installed file $f" >&2; unexpected=1 ;;
    esac
done <"$tmp/tree"
[ "$unexpected" -eq 0 ] || exit 1
if [ -x "$root/bin/ccsmooth" ]; then
    "$root/bin/ccsmooth" --version >/dev/null \
        || { echo "packaging: installed ccsmooth --version failed" >&2; exit 1; }
fi

# Fails unless the program loads libccsmooth from the staged tree (or, with
# "none", links no shared libccsmooth at all).
check_loaded() { # PROGRAM DIR|none
    command -v ldd >/dev/null 2>&1 || return 0
    if [ "$2" = none ]; then
        ! ldd "$1" | grep -q 'libccsmooth\.so' \
            || { echo "packaging: $1 links the shared libccsmooth" >&2; return 1; }
    else
        ldd "$1" | grep 'libccsmooth\.so' | grep -qF "$2/" \
            || { echo "packaging: $1 does not load libccsmooth from $2" >&2; ldd "$1" >&2; return 1; }
    fi
}

# ---- CMake consumer ----
cm_args="-DCMAKE_PREFIX_PATH=$root -DCCS_EXPECT_VERSION=$version"
[ "$have_cl" -eq 1 ] && cm_args="$cm_args -DCCS_REQUIRE_CL=ON"
# shellcheck disable=SC2086
"$CMAKE" -S "$repo/tests/packaging/cmake" -B "$tmp/cmake" $cm_args >"$tmp/cmake.log" 2>&1 \
    && "$CMAKE" --build "$tmp/cmake" >>"$tmp/cmake.log" 2>&1 \
    || { cat "$tmp/cmake.log" >&2; exit 1; }
grep -qF "ccsmooth_DIR:PATH=$dest/" "$tmp/cmake/CMakeCache.txt" \
    || { echo "packaging: CMake did not take ccsmooth from $dest" >&2; exit 1; }
LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} "$tmp/cmake/consumer"
LD_LIBRARY_PATH=$libdir check_loaded "$tmp/cmake/consumer" "$libdir"
"$tmp/cmake/consumer_static"
check_loaded "$tmp/cmake/consumer_static" none
if [ "$have_cl" -eq 1 ]; then
    LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} "$tmp/cmake/consumer_cl"
fi
echo "packaging: cmake consumer ok"

# ---- pkg-config consumer ----
cl_arg=
[ "$have_cl" -eq 1 ] && cl_arg=CL=1
for m in ccsmooth ccsmooth_cl; do
    [ "$m" = ccsmooth ] || [ "$have_cl" -eq 1 ] || continue
    line=$(PKG_CONFIG_PATH=$pcdir PKG_CONFIG_SYSROOT_DIR=$dest "$PKG_CONFIG" --cflags --libs "$m")
    echo "packaging: pkg-config --cflags --libs $m: $line"
    case $line in
        *"-L$libdir "*) ;;
        *) echo "packaging: $m's link line does not point into $dest" >&2; exit 1 ;;
    esac
done
mkdir "$tmp/pc"
PKG_CONFIG_PATH=$pcdir PKG_CONFIG_SYSROOT_DIR=$dest \
    "$MAKE" -s -C "$repo/tests/packaging/pkgconfig" O="$tmp/pc" $cl_arg
LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} "$tmp/pc/consumer"
LD_LIBRARY_PATH=$libdir check_loaded "$tmp/pc/consumer" "$libdir"
if [ "$have_cl" -eq 1 ]; then
    LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} "$tmp/pc/consumer_cl"
fi

# --static against a staged tree holding only the static libraries: the
# archives must come in a working order (ccsmooth_cl, ccsmooth, -lm).
sdest=$tmp/static-destdir
cp -R "$dest" "$sdest"
rm -f "$sdest$prefix/$rel_libdir"/libccsmooth.so*
mkdir "$tmp/pcs"
PKG_CONFIG_PATH=$sdest$prefix/$rel_libdir/pkgconfig PKG_CONFIG_SYSROOT_DIR=$sdest \
    "$MAKE" -s -C "$repo/tests/packaging/pkgconfig" O="$tmp/pcs" STATIC=1 $cl_arg
"$tmp/pcs/consumer"
check_loaded "$tmp/pcs/consumer" none
if [ "$have_cl" -eq 1 ]; then
    "$tmp/pcs/consumer_cl"
    check_loaded "$tmp/pcs/consumer_cl" none
fi
echo "packaging: pkg-config consumer ok"
