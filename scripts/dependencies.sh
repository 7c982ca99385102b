# Sourced by the scripts here: installs the Debian packages a command needs, when missing.
# Runs apt-get update once before the first install; uses sudo when not root.

celldda_require_packages() {
  local missing=()
  local package
  for package in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "celldda: need root (or sudo) to install: ${missing[*]}" >&2; return 1; }
    as_root=(sudo)
  fi
  echo "celldda: installing ${missing[*]}"
  "${as_root[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# What building and testing the library, the tool, the oracle and the properties needs; OpenVDB
# and NanoVDB (whose CMake find module needs TBB and Boost.Iostreams) for the peer modes and the
# test that seed mode is OpenVDB's math::DDA; libpng for `celldda render`; python3 for the gate's
# candidate tests.
celldda_build_packages=(g++ cmake ninja-build libgtest-dev libcgal-dev libgmp-dev libmpfr-dev
  librapidcheck-dev libpng-dev libopenvdb-dev libnanovdb-dev libtbb-dev libboost-iostreams-dev python3)
# The fuzz targets and the sanitizer builds (clang with libFuzzer and the sanitizer runtimes).
celldda_fuzz_packages=(clang libclang-rt-14-dev)
# The benchmarks, their OpenVDB and NanoVDB baselines and the report's plot.
celldda_bench_packages=(libbenchmark-dev gnuplot-nox libembree-dev)
# The coverage report (scripts/coverage).
celldda_coverage_packages=(gcovr)
# The mutation campaign (scripts/mutants): the script, patches, and a compiler cache that makes
# rebuilding restored files a copy.
celldda_mutants_packages=(python3 git ccache)
