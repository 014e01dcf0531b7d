# Sourced by build.sh and harden.sh: puts ccache (Debian's package, installed by setup.sh) in front
# of the compilers, so a rebuild of unchanged files, in this clone or in a fresh clone such as
# CI's, costs a cache lookup instead of a compile. Sets compiler_cache_args for cmake's configure
# step. ROUGHSPHERE_CCACHE=0 turns it off (to time a cold build).
# (An empty launcher also clears one an earlier configure of the same build folder set.)
compiler_cache_args=(-DCMAKE_C_COMPILER_LAUNCHER= -DCMAKE_CXX_COMPILER_LAUNCHER=)
if [[ ${ROUGHSPHERE_CCACHE:-1} != 0 ]] && command -v ccache >/dev/null 2>&1; then
  # Paths under the clone enter the hash relative to it, and the build folder not at all: the
  # only absolute paths a compile sees are in two generated files (build_info.cpp,
  # tests/test_paths.cpp), so another clone hits the cache for every other object.
  export CCACHE_BASEDIR
  CCACHE_BASEDIR=$(pwd)
  export CCACHE_NOHASHDIR=1
  compiler_cache_args=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
