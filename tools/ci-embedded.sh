#!/usr/bin/env bash
# CI embedded stage (issue 6, docs/embedding.md). Run from .ci/run after
# the main tests; assumes tools/setup-debian.sh has run (apt-get update
# done, ./build configured) and installs gcc-arm-none-eabi,
# libnewlib-arm-none-eabi, qemu-system-arm and gcc-multilib itself.
# Budget: a few minutes on 2 cores. Every stage runs; the script fails if
# any failed.
#
#   m4f-float     Cortex-M4F (cross/arm-cortex-m4f.ini), real=float, every
#                 rule, valences 3..8: the core library's symbol check, the
#                 on-target test under qemu-system-arm (MPS2 AN386,
#                 semihosting) and the size probe, which must hold no double
#                 arithmetic
#   m4f-double    the same with real=double (double in software on the M4F)
#   m4f-paper-os  real=float, paper only, valences 3..8, -Os: symbol checks,
#                 sizes
#   m4f-default   real=float, the default rules and valences: symbol checks,
#                 sizes
#   m32           gcc -m32 (cross/i686-linux-m32.ini), double, default
#                 rules and valences: the C suites unit, oracle, fuzz,
#                 hardening and embedded
#   float-host    real=float on the build machine: the embedded suite
#
# Then the size table of these builds and ./build (tools/embedded_sizes.py).
# Environment: STAGES (default all of the above), JOBS (ninja -j, default
# nproc).
set -uo pipefail
# Parsed whole before it runs, like ci-hardening.sh.
{
cd "$(dirname "$0")/.."
# The Meson that configured ./build (tools/setup-debian.sh), never a bare one.
MESON=${MESON:-python3 -m mesonbuild.mesonmain}
STAGES=${STAGES:-"m4f-float m4f-double m4f-paper-os m4f-default m32 float-host"}
JOBS=${JOBS:-$(nproc)}
FAILED=""
T0=$(date +%s)
stage() { echo; echo "=== embedded: $1 ($(( $(date +%s) - T0 )) s elapsed)"; }
fail() { echo "*** embedded stage failed: $1"; FAILED="$FAILED $1"; }
has() { case " $STAGES " in *" $1 "*) return 0;; esac; return 1; }

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
need=""
command -v arm-none-eabi-gcc >/dev/null || need="$need gcc-arm-none-eabi"
[ -e /usr/lib/arm-none-eabi/newlib/libc.a ] || [ -e /usr/lib/arm-none-eabi/lib/libc.a ] \
    || need="$need libnewlib-arm-none-eabi"
command -v qemu-system-arm >/dev/null || need="$need qemu-system-arm"
[ -e /usr/lib/gcc/x86_64-linux-gnu/"$(gcc -dumpversion)"/32/libgcc.a ] || need="$need gcc-multilib"
if [ -n "$need" ]; then
    echo "installing$need"
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $need >/dev/null \
        || { echo "cannot install$need"; exit 1; }
fi
echo "toolchain: $(arm-none-eabi-gcc --version | head -1); $(qemu-system-arm --version | head -1)"

setup() {  # dir, options...
    local dir=$1; shift
    if [ -d "$dir" ]; then $MESON setup --reconfigure "$dir" "$@"; else $MESON setup "$dir" "$@"; fi
}
CORE="-Dcli=disabled -Dopencl=disabled -Dopensubdiv=disabled"
M4F="--cross-file cross/arm-cortex-m4f.ini $CORE -Dtests=false"

# Configure, build, run the embedded suite (verbose: the on-target test's
# report goes to the log).
embedded() {  # name, dir, options...
    local name=$1 dir=$2; shift 2
    local t=$(date +%s) log
    log=$(mktemp)
    if setup "$dir" "$@" >"$log" 2>&1 || { cat "$log"; false; }; then
        if ninja -C "$dir" -j"$JOBS" >/dev/null; then
            $MESON test -C "$dir" --no-rebuild --suite embedded -v 2>&1 \
                | grep -vE '^(>>>|==+|-+|―+|\s*$)' | grep -vE 'MALLOC_PERTURB_|^ *[0-9]+/[0-9]+ .*RUNNING'
            [ "${PIPESTATUS[0]}" -eq 0 ] || fail "$name"
        else
            fail "$name-build"
        fi
    else
        fail "$name-setup"
    fi
    rm -f "$log"
    echo "$name: $(( $(date +%s) - t )) s"
}

if has m4f-float; then
    stage "m4f-float (Cortex-M4F, real=float, every rule, valences 3..8, qemu mps2-an386)"
    embedded m4f-float build-m4f-float $M4F -Dreal=float -Dmax_valence=8 -Dstatic_rules=cc,paper,tuned
fi
if has m4f-double; then
    stage "m4f-double (Cortex-M4F, real=double in software, every rule, valences 3..8)"
    embedded m4f-double build-m4f-double $M4F -Dreal=double -Dmax_valence=8 -Dstatic_rules=cc,paper,tuned
fi
if has m4f-paper-os; then
    stage "m4f-paper-os (Cortex-M4F, real=float, paper only, valences 3..8, -Os)"
    embedded m4f-paper-os build-m4f-paper-os $M4F -Dreal=float -Dmax_valence=8 -Dstatic_rules=paper \
        -Dbuildtype=minsize
fi
if has m4f-default; then
    stage "m4f-default (Cortex-M4F, real=float, default rules and valences)"
    embedded m4f-default build-m4f-default $M4F -Dreal=float
fi
if has m32; then
    stage "m32 (gcc -m32, double, default rules and valences: suites unit, oracle, fuzz, hardening, embedded)"
    t=$(date +%s)
    log=$(mktemp)
    if setup build-m32 --cross-file cross/i686-linux-m32.ini $CORE >"$log" 2>&1 \
        && ninja -C build-m32 -j"$JOBS" >/dev/null; then
        $MESON test -C build-m32 --no-rebuild --print-errorlogs --suite unit --suite oracle --suite fuzz \
            --suite hardening --suite embedded || fail m32
        build-m32/embedded/test_target | grep -E '^(worst|stack high|PASS|FAIL)' || true
    else
        cat "$log"; fail m32-build
    fi
    rm -f "$log"
    echo "m32: $(( $(date +%s) - t )) s"
fi
if has float-host; then
    stage "float-host (real=float on the build machine, valences 3..8: embedded suite)"
    embedded float-host build-float-host $CORE -Dreal=float -Dmax_valence=8 -Dtests=false
fi

stage "sizes"
dirs=()
for d in build-m4f-paper-os:"M4F, one rule" build-m4f-float:"M4F, on-target test" \
         build-m4f-double:"M4F, double" build-m4f-default:"M4F, default tables" \
         build-m32:"i686 (-m32)" build:"x86-64 desktop default"; do
    [ -f "${d%%:*}/lib/libccsmooth.a" ] && dirs+=("${d#*:}=${d%%:*}")
done
[ ${#dirs[@]} -gt 0 ] && { python3 tools/embedded_sizes.py "${dirs[@]}" || fail sizes; }

stage "done in $(( $(date +%s) - T0 )) s"
if [ -n "$FAILED" ]; then echo "embedded FAILED:$FAILED"; exit 1; fi
echo "embedded passed"
exit 0
}
