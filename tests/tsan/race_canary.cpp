// Built only with GLINT_TSAN: a race that ThreadSanitizer must report through the std::thread
// stand-in of glint/core/parallel.h, so that a clean scripts/tsan.sh run means "no race seen"
// and not "the stand-in orders everything". Two pieces of one parallel_for meet at a latch
// (so they surely run at once, on two threads) and then both write `shared` with nothing
// between them; the same with one piece per tile writing a shared scratch through
// enumerable_thread_specific would be a bug, this is the bug on purpose. ctest passes when
// TSan's report names this file (tests/CMakeLists.txt: tsan.StandInRaceIsReported).
#include <cstdio>
#include <latch>

#include "glint/core/parallel.h"

int main() {
  int shared = 0;
  std::latch both(2);
  glint::par::task_arena(2).execute([&] {
    glint::par::parallel_for(0, 2, [&](int i) {
      both.arrive_and_wait();
      shared += i + 1;  // the race
    });
  });
  std::printf("shared = %d\n", shared);
  return 0;
}
