#!/usr/bin/env bash
# test-binary.sh TARBALL ROOT [JOBS] — the binary tarball of `make dist` unpacked in a
# temporary directory, far from the tree and from build/install, and used from there:
#   C    examples/downstream-c through pkg-config (its Makefile: shared with an rpath, and
#        static), and one plain `cc main.c $(pkg-config --cflags --libs modern_robotics_capi)`
#   C++  examples/downstream-cpp through find_package(modern_robotics) against
#        modern_robotics::cpp, ::cpp_static and ::rust (the Rust backend over the C ABI), and
#        through `pkg-config modern_robotics_cpp`
# Every program's output is compared with the reference's numbers (expected.txt).
set -euo pipefail
tarball=$1 root=$2 jobs=${3:-2}
tmp=$(mktemp -d /tmp/mr-binary.XXXXXX); trap 'rm -rf "$tmp"' EXIT
tar -C "$tmp" -xzf "$tarball"
prefix=$(echo "$tmp"/modern-robotics-*)
pcdir=$(dirname "$(find "$prefix" -name modern_robotics_capi.pc | head -1)")
export PKG_CONFIG_PATH=$pcdir
echo "test-binary: $(basename "$tarball") unpacked at $prefix"

# C, through the example's Makefile (shared + static).
c=$tmp/c; mkdir "$c"; cp "$root"/examples/downstream-c/{main.c,Makefile} "$c"/
make --no-print-directory -s -C "$c" app app-static
case "$(ldd "$c/app")" in *"libmodern_robotics_capi.so => $prefix/"*) ;;
  *) echo "app does not load the unpacked libmodern_robotics_capi.so"; ldd "$c/app"; exit 1;; esac
"$c/app" | diff -u "$root/examples/downstream-c/expected.txt" -
"$c/app-static" | diff -u "$root/examples/downstream-c/expected.txt" -
# C, one plain command line.
libdir=$(pkg-config --variable=libdir modern_robotics_capi)
cc -std=c99 -o "$c/app-plain" "$c/main.c" $(pkg-config --cflags --libs modern_robotics_capi) -lm
LD_LIBRARY_PATH=$libdir "$c/app-plain" | diff -u "$root/examples/downstream-c/expected.txt" -
echo "test-binary: C ABI via pkg-config (Makefile shared/static, plain cc): reference's numbers"

# C++, both backends through CMake, the C++ library through pkg-config.
x=$tmp/cpp; mkdir "$x"; cp "$root"/examples/downstream-cpp/{CMakeLists.txt,main.cpp} "$x"/
for b in cpp cpp_static rust; do
  cmake -S "$x" -B "$x/build-$b" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
    -DMR_BACKEND=$b > "$x/configure-$b.log"
  grep -q "$prefix" "$x/build-$b/CMakeCache.txt" || { echo "modern_robotics not found in $prefix"; exit 1; }
  cmake --build "$x/build-$b" -j"$jobs" > "$x/build-$b.log"
  "$x/build-$b/app" > "$x/out-$b.txt"
  "$root/examples/downstream-cpp/check_output.sh" "$x/out-$b.txt" "$root/examples/downstream-cpp/expected.txt"
done
diff -u "$x/out-cpp.txt" "$x/out-rust.txt"
pcdir_cpp=$(dirname "$(find "$prefix" -name modern_robotics_cpp.pc | head -1)")
cpplibdir=$(PKG_CONFIG_PATH=$pcdir_cpp pkg-config --variable=libdir modern_robotics_cpp)
c++ -O2 -o "$x/app-pc" "$x/main.cpp" $(PKG_CONFIG_PATH=$pcdir_cpp pkg-config --cflags --libs modern_robotics_cpp) \
  -Wl,-rpath,"$cpplibdir"
"$x/app-pc" > "$x/out-pc.txt"
"$root/examples/downstream-cpp/check_output.sh" "$x/out-pc.txt" "$root/examples/downstream-cpp/expected.txt"
echo "test-binary: C++ via CMake (modern_robotics::cpp, ::cpp_static, ::rust) and pkg-config: reference's numbers"
