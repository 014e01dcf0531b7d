# The fuzz harnesses: fuzz/fuzz_<name>.cpp, seed corpus fuzz/corpus/<name>, regression inputs
# fuzz/regressions/<name>, and the libraries each links. Included by fuzz/CMakeLists.txt (the
# libFuzzer binaries, clang) and tests/fuzz/CMakeLists.txt (the replay tests, any compiler).
set(ROUGHSPHERE_FUZZ_HARNESSES units csv_import wpd_import scene hdf5)
set(ROUGHSPHERE_FUZZ_LIBS_units roughsphere::units)
set(ROUGHSPHERE_FUZZ_LIBS_csv_import roughsphere::datasets)
set(ROUGHSPHERE_FUZZ_LIBS_wpd_import roughsphere::datasets)
set(ROUGHSPHERE_FUZZ_LIBS_scene roughsphere::scenes)
set(ROUGHSPHERE_FUZZ_LIBS_hdf5 roughsphere::datasets)
