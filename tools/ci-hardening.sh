#!/usr/bin/env bash
# CI hardening stages (issue 4). Run from .ci/run after the normal build and
# README's test command; assumes tools/setup-debian.sh has run (./build
# exists, with the CLI when tinygltf was found) and installs clang-14,
# libclang-rt-14-dev and valgrind itself. Budget: <= 25 minutes on 2 cores,
# fuzzing <= 10 of them. Every stage runs; the script fails if any failed.
#
#   1. asan      gcc ASan+UBSan build (build-asan), the whole test suite
#   2. valgrind  `meson test -C build --setup valgrind` (all tests but
#                VALGRIND_SKIP), then the CLI under memcheck on a few meshes
#   3. tsan      gcc ThreadSanitizer build (build-tsan): the thread tests
#   4. fuzz      clang-14 libFuzzer+ASan+UBSan build (build-fuzz): each
#                target for FUZZ_SECONDS (2 at a time), executions printed;
#                any crash/leak/timeout input is copied to
#                tests/fuzz/regressions/<target>/ (commit it: the normal
#                suite replays it) and fails the stage
#
# Environment: STAGES (default "asan valgrind tsan fuzz"), FUZZ_SECONDS
# (per target, default 180 with FUZZ_JOBS=2: 5 targets -> 9 minutes), FUZZ_JOBS,
# VALGRIND_SKIP (test names), VALGRIND_SKIP_SUITES, JOBS (ninja -j, default: nproc), BUILD (the
# plain build dir the valgrind stage uses, default build).
set -uo pipefail
# Parsed whole before it runs ({ ... exit; }), so editing this file during a
# run cannot change the run.
{
cd "$(dirname "$0")/.."
ROOT=$PWD
# The Meson that configured ./build (tools/setup-debian.sh): never a bare
# `meson`, which may be missing or Debian's older one.
MESON=${MESON:-python3 -m mesonbuild.mesonmain}
STAGES=${STAGES:-"asan valgrind tsan fuzz"}
FUZZ_SECONDS=${FUZZ_SECONDS:-180}
FUZZ_JOBS=${FUZZ_JOBS:-2}
JOBS=${JOBS:-$(nproc)}
MESHES=$ROOT/tests/data/meshes
BUILD=${BUILD:-build}
# Too slow under memcheck for the CI budget: long numeric sweeps (minutes
# natively or 10+ minutes under memcheck: test_threads runs 2 x 20 rounds
# x 20 000 samples), node + the glTF validator, OpenCL (PoCL's JIT). All of
# them run in the ASan stage; threads also in the TSan stage, and
# hard_threads runs under valgrind in a reduced form. test_update (768
# mesh configurations, 13 s natively) took over 16 minutes under memcheck:
# it runs in the ASan stage, its thread section in the TSan stage; so
# does test_sample_set (5 s natively, 288 surfaces).
# test_osd_bf_crease (25 s, 2.9 GB natively: refinement to level 8) runs
# in the ASan stage; so do its two should_fail runs, whose expected failure
# would hide a memcheck error. Likewise in the ASan stage only, for their
# time (natively, on 2 cores): crease_oracle (15 s, 8 M points),
# test_osd_creases and its should_fail run (36 s and 13 s, 3 GB),
# test_osd_fvar and its should_fail run (110 s and 50 s: 89 M corners),
# test_semi_region (60 s, 456 configurations); memcheck's 30-75x would
# take hours.
# The opencl suite is left out whole: PoCL loads LLVM through ld.so, where
# memcheck reports reads inside the dynamic loader (dl-load.c) that are not
# ours.
VALGRIND_SKIP_SUITES=${VALGRIND_SKIP_SUITES:-"opencl"}
VALGRIND_SKIP=${VALGRIND_SKIP:-"test_derivatives test_continuity test_size_query test_limit_point test_threads test_tuned test_surface_curvature test_update test_sample_set patch_oracle mesh_oracle cli_tessellate cli_gltf_validator cli_curvature test_osd_limit cl_eval test_osd_bf_crease test_osd_bf_crease_fails test_osd_bf_crease_fails_blend crease_oracle test_osd_creases test_osd_creases_fails test_osd_fvar test_osd_fvar_drops_creases test_semi_region"}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:abort_on_error=1:print_stacktrace=1}
FAILED=""
T0=$(date +%s)

stage() { echo; echo "=== hardening: $1 ($(( $(date +%s) - T0 )) s elapsed)"; }
fail() { echo "*** hardening stage failed: $1"; FAILED="$FAILED $1"; }
has() { case " $STAGES " in *" $1 "*) return 0;; esac; return 1; }

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
need=""
command -v clang-14 >/dev/null || need="$need clang-14"
[ -e /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux/libclang_rt.fuzzer-x86_64.a ] \
    || ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 \
    || need="$need libclang-rt-14-dev"
command -v valgrind >/dev/null || need="$need valgrind"
if [ -n "$need" ]; then
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y $need || { echo "cannot install$need"; exit 1; }
fi

setup() {  # dir, options...
    local dir=$1; shift
    if [ -d "$dir" ]; then $MESON setup --reconfigure "$dir" "$@"; else $MESON setup "$dir" "$@"; fi
}

# ---- 1. ASan + UBSan -------------------------------------------------------
if has asan; then
    stage "asan (gcc, -Db_sanitize=address,undefined)"
    if setup build-asan -Db_sanitize=address,undefined -Db_lundef=false >/dev/null \
        && ninja -C build-asan -j"$JOBS"; then
        $MESON test -C build-asan --no-rebuild --print-errorlogs --timeout-multiplier 3 || fail asan
    else
        fail asan-build
    fi
fi

# ---- 2. valgrind -----------------------------------------------------------
if has valgrind; then
    stage "valgrind ($MESON test -C $BUILD --setup valgrind)"
    ninja -C "$BUILD" -j"$JOBS" >/dev/null || fail valgrind-build
    tests=()
    while read -r t; do
        suite=${t%% - *}
        name=${t##* - }; name=${name#*:}; name=${name%% *}
        case " $VALGRIND_SKIP " in *" $name "*) continue;; esac
        case " $VALGRIND_SKIP_SUITES " in *" $suite "*) continue;; esac
        tests+=("$name")
    done < <($MESON test -C "$BUILD" --list 2>/dev/null | grep ' - ')
    echo "valgrind: ${#tests[@]} tests; skipped: $VALGRIND_SKIP, suites $VALGRIND_SKIP_SUITES"
    $MESON test -C "$BUILD" --no-rebuild --setup valgrind --timeout-multiplier 10 --print-errorlogs "${tests[@]}" || fail valgrind
    if [ -x "$BUILD"/cli/ccsmooth ]; then
        VG="valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible --quiet"
        out=$(mktemp -d)
        cli() {  # expected-rc, args...
            local want=$1; shift
            $VG "$BUILD"/cli/ccsmooth "$@" >"$out/stdout" 2>"$out/stderr" </dev/null
            local rc=$?
            if [ "$rc" -eq 99 ] || { [ "$want" = 0 ] && [ "$rc" -ne 0 ]; } || { [ "$want" != 0 ] && [ "$rc" -eq 0 ]; }; then
                echo "valgrind cli: ccsmooth $* -> rc $rc"; cat "$out/stderr"; fail valgrind-cli
            else
                echo "valgrind cli: ccsmooth $* -> rc $rc, clean"
            fi
        }
        cli 0 tessellate "$MESHES/catmark_cube.obj" -o "$out/cube.glb" --level 3
        cli 0 tessellate "$MESHES/catmark_torus.obj" -o "$out/torus.gltf" --tolerance 0.01 --curvature
        cli 0 tessellate "$MESHES/catmark_pyramid.obj" -o "$out/pyr.glb" --level 2 --scheme cc --ptex-uv
        cli 0 tessellate "$ROOT/examples/$(ls examples | grep -m1 '\.obj$')" -o "$out/ex.glb" --level 2
        cli 0 tessellate "$MESHES/catmark_smoothtris0.obj" -o "$out/tris.glb" --level 1 --scheme tuned
        cli 0 info "$MESHES/catmark_toroidal_tet.obj"
        cli 0 curvature "$MESHES/catmark_cube.obj"
        printf '0 0 0\n1 0.5 0.5\n2 1e-300 0\n' > "$out/samples"
        $VG "$BUILD"/cli/ccsmooth eval "$MESHES/catmark_cube.obj" <"$out/samples" >"$out/eval" 2>"$out/stderr"
        rc=$?; echo "valgrind cli: ccsmooth eval catmark_cube.obj -> rc $rc"; [ "$rc" -eq 0 ] || { cat "$out/stderr"; fail valgrind-cli; }
        # Error paths: must fail cleanly (non-zero, no memcheck error or leak).
        cli 1 tessellate "$ROOT/tests/data/bad/nonmanifold_edge.obj" -o "$out/x.glb"
        cli 1 tessellate "$ROOT/tests/data/bad/binary_junk.bin" -o "$out/x.glb"
        cli 1 info "$ROOT/tests/data/bad/index_beyond.obj"
        cli 1 tessellate "$out/missing.obj" -o "$out/x.glb"
        rm -rf "$out"
    else
        echo "valgrind cli: $BUILD/cli/ccsmooth not built (no tinygltf/C++), skipped"
    fi
fi

# ---- 3. ThreadSanitizer ----------------------------------------------------
if has tsan; then
    stage "tsan (gcc, -Db_sanitize=thread)"
    if setup build-tsan -Db_sanitize=thread -Db_lundef=false -Dcli=auto -Dopensubdiv=disabled \
            -Dopencl=disabled >/dev/null \
        && ninja -C build-tsan -j"$JOBS" tests/hardening/test_hard_threads tests/unit/test_threads \
            tests/unit/test_update tests/unit/test_sample_set; then
        TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
            $MESON test -C build-tsan --no-rebuild --print-errorlogs hard_threads test_threads || fail tsan
        # Shared updates (ccs_surface_update_part from several threads) and
        # double buffering: the thread section of test_update.
        CCS_TEST_THREADS_ONLY=1 TSAN_OPTIONS=halt_on_error=1:exitcode=66 build-tsan/tests/unit/test_update \
            >build-tsan/test_update_tsan.log 2>&1 || { tail -40 build-tsan/test_update_tsan.log; fail tsan-update; }
        grep -cE 'identical|no interference' build-tsan/test_update_tsan.log | sed 's/^/tsan: test_update thread checks passed: /'
        # One prepared sample set evaluated from 1..6 threads at once.
        CCS_TEST_THREADS_ONLY=1 TSAN_OPTIONS=halt_on_error=1:exitcode=66 build-tsan/tests/unit/test_sample_set \
            >build-tsan/test_sample_set_tsan.log 2>&1 || { tail -40 build-tsan/test_sample_set_tsan.log; fail tsan-sample-set; }
        grep -c 'identical' build-tsan/test_sample_set_tsan.log | sed 's/^/tsan: test_sample_set thread checks passed: /'
        # The tool's threads: the surface built alongside the topology and
        # triangles, evaluation threads streaming into the file (a race in
        # them was found this way), in memory with curvature, adaptive.
        if ninja -C build-tsan -j"$JOBS" cli/ccsmooth >/dev/null 2>&1; then
            tdir=$(mktemp -d)
            tclean=yes
            for opts in "--level 4 --threads 3" "--level 3 --curvature" "--tolerance 0.001"; do
                # shellcheck disable=SC2086
                TSAN_OPTIONS=halt_on_error=1:exitcode=66 build-tsan/cli/ccsmooth tessellate \
                    examples/cage.obj -o "$tdir/t.glb" $opts --quiet || { fail "tsan cli ($opts)"; tclean=no; }
            done
            rm -rf "$tdir"
            [ "$tclean" = yes ] && echo "tsan cli: 3 tessellations clean"
        else
            echo "tsan cli: ccsmooth not built (no tinygltf/C++), skipped"
        fi
    else
        fail tsan-build
    fi
fi

# ---- 4. libFuzzer ----------------------------------------------------------
if has fuzz; then
    stage "fuzz (clang-14 libFuzzer + ASan + UBSan, ${FUZZ_SECONDS}s per target, $FUZZ_JOBS at a time)"
    targets="fuzz_obj fuzz_build fuzz_eval fuzz_patch fuzz_update"
    if CC=clang-14 CXX=clang++-14 setup build-fuzz -Db_sanitize=address,undefined -Db_lundef=false \
            -Dc_args=-fsanitize=fuzzer-no-link -Dbuildtype=debugoptimized \
            -Dcli=disabled -Dopensubdiv=disabled -Dopencl=disabled -Dtests=true >/dev/null \
        && ninja -C build-fuzz -j"$JOBS" $(for t in $targets; do echo tests/hardening/$t; done); then
        work=$(mktemp -d)
        run_target() {
            local t=$1 dict=""
            mkdir -p "$work/$t/corpus" "$work/$t/art"
            cp "tests/fuzz/seeds/$t/"* "$work/$t/corpus/" 2>/dev/null
            find "tests/fuzz/regressions/$t" -type f ! -name '.*' -exec cp {} "$work/$t/corpus/" \;
            [ "$t" = fuzz_obj ] && dict="-dict=tests/fuzz/obj.dict"
            build-fuzz/tests/hardening/$t $dict -max_total_time="$FUZZ_SECONDS" -timeout=20 \
                -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
                -artifact_prefix="$work/$t/art/" "$work/$t/corpus" >"$work/$t/log" 2>&1
            echo $? >"$work/$t/rc"
        }
        set -- $targets
        while [ $# -gt 0 ]; do
            pids=""
            for _ in $(seq "$FUZZ_JOBS"); do
                [ $# -gt 0 ] || break
                run_target "$1" & pids="$pids $!"; shift
            done
            wait $pids
        done
        total=0
        for t in $targets; do
            execs=$(grep -m1 'stat::number_of_executed_units' "$work/$t/log" | awk '{print $2}')
            secs=$(grep -m1 'Done [0-9]* runs in' "$work/$t/log" | sed 's/.* in \([0-9]*\) second.*/\1/')
            rc=$(cat "$work/$t/rc")
            echo "fuzz: $t: ${execs:-?} executions in ${secs:-?} s, corpus $(ls "$work/$t/corpus" | wc -l) inputs, rc $rc"
            total=$((total + ${execs:-0}))
            # A slow unit or a timeout is a finding only if it reproduces
            # alone: on a loaded 2-core machine libFuzzer also saves inputs
            # that were slow only because the cores were busy.
            real=0 load=0
            for a in "$work/$t/art/"*; do
                [ -e "$a" ] || continue
                case $(basename "$a") in
                    slow-unit-*) limit=10 ;;
                    timeout-*) limit=20 ;;
                    *) limit=0 ;;
                esac
                if [ "$limit" -gt 0 ]; then
                    t1=$(date +%s%N)
                    timeout 300 build-fuzz/tests/hardening/$t -timeout=300 -report_slow_units=300 -rss_limit_mb=2048 \
                        "$a" >"$work/$t/replay" 2>&1
                    rrc=$? ms=$(( ($(date +%s%N) - t1) / 1000000 ))
                    if [ "$rrc" -eq 0 ] && [ "$ms" -lt $((limit * 1000)) ]; then
                        echo "fuzz: $t: $(basename "$a") replays alone in $ms ms (limit ${limit} s): the machine was busy, not a finding"
                        load=1
                        continue
                    fi
                    echo "fuzz: $t: $(basename "$a") reproduces alone: rc $rrc in $ms ms"
                fi
                real=1
                grep -E 'invariant failed|ERROR|runtime error|SUMMARY' "$work/$t/log" | head -20
                mkdir -p "tests/fuzz/regressions/$t"
                dup=""
                for r in "tests/fuzz/regressions/$t/"*; do
                    [ -f "$r" ] && cmp -s "$a" "$r" && dup=$r
                done
                if [ -n "$dup" ]; then
                    echo "fuzz: $t: finding is the known regression $dup"
                else
                    cp "$a" "tests/fuzz/regressions/$t/"
                    echo "fuzz: $t: finding saved as tests/fuzz/regressions/$t/$(basename "$a")"
                fi
            done
            # rc != 0 with no artifact (or only load-slow ones that do not
            # explain it) is a failure too: the log says why.
            if [ "$real" -eq 1 ] || { [ "$rc" -ne 0 ] && [ "$load" -eq 0 ]; }; then
                [ "$real" -eq 1 ] || tail -20 "$work/$t/log"
                fail "fuzz-$t"
            fi
        done
        echo "fuzz: $total executions in total"
        rm -rf "$work"
    else
        fail fuzz-build
    fi
fi

stage "done in $(( $(date +%s) - T0 )) s"
if [ -n "$FAILED" ]; then echo "hardening FAILED:$FAILED"; exit 1; fi
echo "hardening passed"
exit 0
}
