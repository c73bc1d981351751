# Sourced by scripts/test.sh --sanitize and scripts/fuzz.sh: the one instrumented
# build tree both use (clang-14; every fpx target under ASan + UBSan with the
# fuzzer's coverage hooks; tests and fuzz harnesses; no benchmarks) and the
# sanitizer runtime options of the test suites.
FPX_SANITIZE_BUILD_DIR=${FPX_SANITIZE_BUILD_DIR:-build-sanitize}
FPX_SANITIZE_PACKAGES=(clang-14 libclang-rt-14-dev)
FPX_SANITIZE_CMAKE_ARGS="-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
-DFPX_SANITIZE=ON -DFPX_FUZZ=ON -DFPX_BUILD_BENCH=OFF -DFPX_BUILD_PYTHON=OFF"
# Suppressions cover third-party code only (see the files).
FPX_SANITIZE_SUPP_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
FPX_LSAN_OPTIONS="suppressions=$FPX_SANITIZE_SUPP_DIR/lsan.supp:print_suppressions=0"
FPX_UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$FPX_SANITIZE_SUPP_DIR/ubsan.supp"
