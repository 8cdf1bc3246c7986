#!/usr/bin/env bash
# The installed tree used as a user would use it, from outside the build:
# `cmake --install` into a fresh prefix, then
#   - the tree holds the header, libancf.so (+ SONAME link), libancf.a,
#     ancf.pc, the CMake package and the CLI;
#   - include/ancf/ancf.h compiles alone (C11 strict, and C++ if g++ is there);
#   - bin/ancf --help runs and loads the installed libancf.so (RPATH);
#   - examples/step_pendulum.c builds with pkg-config (shared), with
#     pkg-config --static (libancf.a), with find_package(ancf) against
#     ancf::ancf and ancf::ancf_static, and every binary runs the flexible
#     pendulum without LD_LIBRARY_PATH, printing its 0.1 s rows to t_end.
# Usage: check_install.sh BUILD_DIR SOURCE_DIR [SANITIZE(ON/OFF)]
# The prefix and example builds are in a temporary directory, removed on
# success and kept (its path printed) on failure.
# shellcheck disable=SC2015,SC2054
# (`test && ok || bad`: ok always succeeds; the commas are in compiler flags)
set -u
build=$1 src=$2 sanitize=${3:-OFF}
work=$(mktemp -d "${TMPDIR:-/tmp}/ancf-install-check.XXXXXX") || exit 1
prefix=$work/prefix
case_file=$src/cases/benchmarks/flexible_pendulum.yaml
fail=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fail=1; }
# Runs a command with its output in $work/$1.log, shown if it fails.
logged() {
  local log=$work/$1.log; shift
  if "$@" >"$log" 2>&1; then return 0; fi
  echo "--- $* (exit $?):"; tail -n 40 "$log"; return 1
}
# The user's environment: nothing from the build tree on the loader path.
unset LD_LIBRARY_PATH

cc=${CC:-cc}
# An ASan/UBSan build's library needs the sanitizer runtimes in the
# program too (the flags are not part of the library's interface).
san_flags=()
cmake_san=()
if [ "$sanitize" = ON ]; then
  san_flags=(-fsanitize=address,undefined)
  cmake_san=(-DCMAKE_C_FLAGS=-fsanitize=address,undefined
             -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
fi
strict=(-std=c11 -Wall -Wextra -Wpedantic -Werror)

# ---- install -------------------------------------------------------------
logged install cmake --install "$build" --prefix "$prefix" \
  || { bad "cmake --install $build --prefix $prefix"; echo "kept: $work"; exit 1; }
ok "cmake --install into $prefix"
pc=$(find "$prefix" -name ancf.pc -path '*/pkgconfig/*' | head -n 1)
[ -n "$pc" ] || { bad "no ancf.pc under $prefix"; echo "kept: $work"; exit 1; }
libdir=$(dirname "$(dirname "$pc")")
for f in include/ancf/ancf.h bin/ancf; do
  [ -f "$prefix/$f" ] && ok "$f" || bad "$prefix/$f missing"
done
for f in libancf.a libancf.so libancf.so.0 cmake/ancf/ancfConfig.cmake \
         cmake/ancf/ancfConfigVersion.cmake cmake/ancf/ancfTargets.cmake; do
  [ -e "$libdir/$f" ] && ok "${libdir#"$prefix"/}/$f" || bad "$libdir/$f missing"
done
soname=$(readelf -d "$libdir/libancf.so" 2>/dev/null | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$soname" = libancf.so.0 ] && ok "SONAME libancf.so.0" || bad "SONAME is '$soname'"

export PKG_CONFIG_PATH=$libdir/pkgconfig
version=$(pkg-config --modversion ancf 2>&1)
[ "$version" = 0.2.0 ] && ok "pkg-config ancf version $version" || bad "pkg-config ancf: $version"

# Does program $1 load libancf.so from the prefix (not the build tree)?
loads_installed() {
  local path
  path=$(ldd "$1" 2>/dev/null | sed -n 's/.*libancf\.so\.0 => \([^ ]*\) .*/\1/p')
  [ -n "$path" ] && [ "$(readlink -f "$path")" = "$(readlink -f "$libdir/libancf.so.0")" ]
}

# ---- the header alone ----------------------------------------------------
printf '#include <ancf/ancf.h>\nint main(void) { return ANCF_OK; }\n' >"$work/header.c"
if logged header_c "$cc" "${strict[@]}" -fsyntax-only -I"$prefix/include" "$work/header.c"; then
  ok "ancf.h alone: $cc ${strict[*]}"
else
  bad "ancf.h does not compile alone in C11"
fi
if command -v g++ >/dev/null; then
  cp "$work/header.c" "$work/header.cpp"
  if logged header_cxx g++ -std=c++11 -Wall -Wextra -Wpedantic -Werror -fsyntax-only \
       -I"$prefix/include" "$work/header.cpp"; then
    ok "ancf.h alone: g++ -std=c++11 -Wall -Wextra -Wpedantic -Werror"
  else
    bad "ancf.h does not compile alone in C++"
  fi
fi

# ---- the installed CLI ---------------------------------------------------
if logged cli_help "$prefix/bin/ancf" --help && grep -q ancf "$work/cli_help.log"; then
  ok "bin/ancf --help"
else
  bad "bin/ancf --help"
fi
loads_installed "$prefix/bin/ancf" && ok "bin/ancf loads $libdir/libancf.so.0" \
  || bad "bin/ancf does not load the installed library: $(ldd "$prefix/bin/ancf" | grep libancf)"

# ---- the example, four ways ----------------------------------------------
# Runs example binary $2 (named $1) on the case: exit 0, a row every 0.1 s
# up to t_end = 1 (flexible_pendulum.yaml).
run_example() {
  local name=$1 exe=$2
  [ -x "$exe" ] || { bad "$name: not built"; return; }
  if ! logged "run_$name" "$exe" "$case_file"; then
    bad "$name: exit non-zero"; return
  fi
  local rows
  rows=$(grep -c '^t = .* tip = (' "$work/run_$name.log")
  if [ "$rows" -ge 10 ] && grep -q '^t = 1\.000 ' "$work/run_$name.log"; then
    ok "$name: exit 0, $rows rows, last: $(tail -n 1 "$work/run_$name.log")"
  else
    bad "$name: expected 10 rows to t = 1.000, got:"; cat "$work/run_$name.log"
  fi
}

# pkg-config, shared: the prefix's lib/ in the binary's RPATH. (pkg-config's
# output is split into words on purpose, as in any Makefile.)
# shellcheck disable=SC2046
if logged pc_shared "$cc" "${strict[@]}" "${san_flags[@]}" "$src/examples/step_pendulum.c" \
     -o "$work/step_pendulum_pc" $(pkg-config --cflags --libs ancf) -Wl,-rpath,"$libdir"; then
  ok "built with pkg-config --cflags --libs ancf"
  loads_installed "$work/step_pendulum_pc" || bad "pkg-config build does not load $libdir/libancf.so.0"
  run_example pkg-config "$work/step_pendulum_pc"
else
  bad "build with pkg-config (shared)"
fi

# pkg-config --static: libancf.a (-Bstatic just around -lancf: the .so
# lies next to it), its Libs.private dependencies shared.
static_libs=$(pkg-config --static --libs ancf | sed 's/-lancf\b/-Wl,-Bstatic -lancf -Wl,-Bdynamic/')
# shellcheck disable=SC2046,SC2086
if logged pc_static "$cc" "${strict[@]}" "${san_flags[@]}" "$src/examples/step_pendulum.c" \
     -o "$work/step_pendulum_static" $(pkg-config --static --cflags ancf) $static_libs; then
  ok "built with pkg-config --static (libancf.a)"
  if readelf -d "$work/step_pendulum_static" | grep -q 'NEEDED.*libancf'; then
    bad "the static build needs libancf.so"
  fi
  run_example pkg-config-static "$work/step_pendulum_static"
else
  bad "build with pkg-config --static"
fi

# CMake: examples/CMakeLists.txt with find_package(ancf), both targets.
for variant in shared static; do
  dir=$work/examples-$variant
  flag=OFF; [ $variant = static ] && flag=ON
  if logged "cmake_$variant" cmake -S "$src/examples" -B "$dir" -DCMAKE_PREFIX_PATH="$prefix" \
       -DANCF_EXAMPLES_STATIC=$flag "${cmake_san[@]}" \
     && logged "cmake_${variant}_build" cmake --build "$dir"; then
    ok "built with find_package(ancf), ancf::ancf$([ $variant = static ] && echo _static)"
    if [ $variant = shared ]; then
      loads_installed "$dir/step_pendulum" || bad "CMake build does not load $libdir/libancf.so.0"
    fi
    run_example "cmake-$variant" "$dir/step_pendulum"
  else
    bad "build with find_package(ancf) ($variant)"
  fi
done

if [ $fail = 0 ]; then rm -rf "$work"; else echo "kept: $work"; fi
exit $fail
