// A crash or hang of the HDF5 library on a corrupt file must become a DataError, not take the
// caller down: the reader runs first in a child process (datasets/src/isolated_read.hpp).
#include <catch2/catch.hpp>
#include <pthread.h>
#include <unistd.h>

#include <csignal>

#include "../../datasets/src/isolated_read.hpp"
#include "../sanitized_build.hpp"
#include "example_sets.hpp"
#include "roughsphere/datasets/data_error.hpp"
#include "roughsphere/datasets/store.hpp"
#include "temp_dir.hpp"

using namespace roughsphere;
using datasets::DataError;
using datasets::ReadOptions;
using Catch::Matchers::Contains;

TEST_CASE("probe_in_child turns crashes, hangs and errors of a reader into DataErrors",
          "[datasets][corrupt]") {
  const ReadOptions quick{true, 1};
  CHECK_NOTHROW(datasets::detail::probe_in_child("f.h5", [] {}, quick));
  CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [] { std::raise(SIGSEGV); }, quick),
                    Contains("f.h5: the HDF5 library crashed reading this file (signal 11"));
  CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [] { std::abort(); }, quick),
                    Contains("crashed") && Contains("signal 6"));
  // A busy loop (unsigned: a signed counter would overflow, which UBSan ends with exit status 1).
  CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [] { for (volatile unsigned i = 0;; i = i + 1u) {} }, quick),
                    Contains("f.h5: the HDF5 library did not finish reading within 1 s"));
  try {
    datasets::detail::probe_in_child("f.h5", [] { throw DataError("f.h5", 7, "bad cell"); }, quick);
    FAIL("no error");
  } catch (const DataError& e) {
    CHECK(e.file() == "f.h5");
    CHECK(e.line() == 7);
    CHECK(std::string(e.what()) == "f.h5:7: bad cell");
  }
  CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [] { throw std::bad_alloc(); }, quick),
                    Contains("f.h5: cannot read (corrupt file?)"));
  // Isolation off: the reader is not run here at all (the caller reads in process).
  CHECK_NOTHROW(datasets::detail::probe_in_child("f.h5", [] { std::raise(SIGSEGV); }, ReadOptions{false, 1}));
}

// Before, only the child's alarm(timeout) bounded a read: each reader below made the caller wait
// forever (a stopped child ignores SIGALRM; a blocked or ignored SIGALRM never ends it).
TEST_CASE("a reader that escapes the child's alarm is still stopped by the caller's deadline",
          "[datasets][corrupt]") {
  const ReadOptions quick{true, 1};
  const std::string message = "f.h5: the HDF5 library did not finish reading within 1 s";
  // Waits forever (until a signal's default action ends it; ignored and blocked ones do not).
  const auto loop = [] {
    for (;;) ::pause();
  };
  SECTION("SIGALRM blocked in the calling thread (inherited by the child)") {
    sigset_t alarm_only, before;
    sigemptyset(&alarm_only);
    sigaddset(&alarm_only, SIGALRM);
    ::pthread_sigmask(SIG_BLOCK, &alarm_only, &before);
    CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", loop, quick), Contains(message));
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
  }
  SECTION("the reader ignores SIGALRM") {
    CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [loop] { std::signal(SIGALRM, SIG_IGN); loop(); }, quick),
                      Contains(message));
  }
  SECTION("the reader stops itself") {
    CHECK_THROWS_WITH(datasets::detail::probe_in_child("f.h5", [] { std::raise(SIGSTOP); }, quick),
                      Contains(message));
  }
}

TEST_CASE("a byte flipped anywhere in a file gives a result or a DataError, never a crash",
          "[datasets][corrupt]") {
  // HDF5 1.10.8 segfaults, aborts or loops on some single-byte corruptions of files like this one:
  // flipping each of its 13312 bytes in turn gave 326 segfaults, 54 hangs and 2 aborts. Every 23rd
  // byte is tried here (an isolated read costs a fork, about 20 ms), every 101st in a sanitizer
  // build (forks are far dearer there, and fuzz_hdf5 mutates these files at random in the same
  // run); this test survives only if every crash is contained.
  test::TempDir dir;
  const auto good = dir / "good.h5";
  datasets::write_data_file(good, {test::example_set("a"), test::example_set("b")},
                            datasets::Overwrite::refuse);
  const std::string bytes = test::read_bytes(good);
  const auto bad = dir / "flipped.h5";
  int accepted = 0, refused = 0;
  const std::size_t stride = test::kSanitizedBuild ? 101 : 23;
  for (std::size_t i = 0; i < bytes.size(); i += stride) {
    std::string b = bytes;
    b[i] = static_cast<char>(b[i] ^ 0xff);
    test::write_text(bad, b);
    try {
      const auto f = datasets::read_data_file(bad, ReadOptions{true, 2});
      ++accepted;  // a flipped data or padding byte: still a valid file, maybe other numbers
      CHECK(datasets::validation_errors(f.sets.at(0)).empty());
    } catch (const DataError& e) {
      ++refused;
      if (e.file() != bad.string()) FAIL_CHECK("error does not name the file: " << e.what());
    }
  }
  INFO(accepted << " flips accepted, " << refused << " refused");
  CHECK(refused > (test::kSanitizedBuild ? 4 : 20));
  CHECK(accepted + refused == int((bytes.size() + stride - 1) / stride));
}
