// The parallel primitives glint uses, in namespace glint::par: oneTBB's parallel_for,
// blocked_range, blocked_range2d, enumerable_thread_specific, task_arena, this_task_arena,
// info and global_control, under the same names. The only file that includes TBB.
//
// Normally each name is oneTBB's own (a using-declaration or namespace alias): the code that
// runs is exactly oneTBB's, with nothing added.
//
// With GLINT_TSAN (the ThreadSanitizer build, scripts/tsan.sh) each is a small std::thread
// stand-in instead, and TBB is not linked. Debian's libtbb is not instrumented, so TSan cannot
// see the order its scheduler gives a task's writes and the join that waits for them, and
// reports every TBB-parallel path as racy; std::thread's create and join, std::mutex and
// std::atomic it sees. The stand-in keeps the semantics glint relies on, not TBB's speed:
// - parallel_for over a range splits it into pieces of at most its grain size (an index
//   range: one index a piece) and runs them on the calling thread plus up to
//   max_concurrency() - 1 threads started for this call and joined before it returns; the
//   first exception a body throws is rethrown in the caller after the join, and the pieces
//   not started by then are skipped. Which thread runs which piece is not fixed (it is not
//   under TBB either): glint's output does not depend on it.
// - A task_arena of N threads limits every parallel_for run inside execute(), nested ones
//   included, to N threads together (threads run in the arena's name, however many callers
//   share it, never exceed N - 1 plus the callers); the started threads run in that arena.
// - enumerable_thread_specific<T>::local() is one default-constructed T per thread, made on
//   its first call; only local() is provided (all glint calls).
// - The stand-in's own bookkeeping orders nothing it need not: the piece counter and the
//   arena's thread count are relaxed atomics, and local() takes its lock only on a thread's
//   first call (later calls find the T in a per-thread cache), so one piece's accesses are
//   ordered before another's only by a thread's start and join, as a task's are in TBB. A
//   lock taken per call would hide a race between two pieces that ran one after the other
//   on two threads.
// - info::default_concurrency() is the number of CPUs this process may run on; global_control
//   does nothing (the stand-in never caps an arena's threads below what it asked for).
#pragma once

#include <cstddef>
#include <string>

#ifndef GLINT_TSAN

#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/version.h>

namespace glint::par {

using tbb::blocked_range;
using tbb::blocked_range2d;
using tbb::enumerable_thread_specific;
using tbb::global_control;
using tbb::parallel_for;
using tbb::task_arena;
namespace info = tbb::info;
namespace this_task_arena = tbb::this_task_arena;

// For `glint --version`: "oneTBB 2021.8.0 (interface 12080)".
inline std::string runtime_version() {
  return std::string("oneTBB ") + TBB_runtime_version() + " (interface " +
         std::to_string(TBB_runtime_interface_version()) + ")";
}

}  // namespace glint::par

#else  // GLINT_TSAN: the std::thread stand-in

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace glint::par {

namespace info {
// The CPUs this process may run on (as TBB counts them), at least 1.
inline int default_concurrency() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return std::max(1, int(std::thread::hardware_concurrency()));
}
}  // namespace info

namespace detail {

// One arena's limit: `spare` threads may still be started in its name.
struct ArenaState {
  explicit ArenaState(int n) : concurrency(n), spare(n - 1) {}
  const int concurrency;
  std::atomic<int> spare;
};

// The arena of a thread that never entered one, like TBB's implicit arena (a stand-in's
// process-wide object: TBB keeps the same state inside libtbb).
inline ArenaState& implicit_arena() {
  static ArenaState arena(info::default_concurrency());
  return arena;
}

// The arena this thread runs in; nullptr: the implicit one.
inline thread_local ArenaState* t_arena = nullptr;

inline ArenaState& current_arena() {
  return t_arena ? *t_arena : implicit_arena();
}

// Makes `a` this thread's arena until the scope ends.
class ArenaScope {
 public:
  explicit ArenaScope(ArenaState* a) : m_previous(std::exchange(t_arena, a)) {}
  ~ArenaScope() { t_arena = m_previous; }
  ArenaScope(const ArenaScope&) = delete;
  ArenaScope& operator=(const ArenaScope&) = delete;

 private:
  ArenaState* m_previous;
};

// Takes up to `want` of the arena's spare threads; returns how many it got.
inline int take_threads(ArenaState& a, int want) {
  int have = a.spare.load(std::memory_order_relaxed);
  while (want > 0 && have > 0) {
    const int take = std::min(want, have);
    if (a.spare.compare_exchange_weak(have, have - take, std::memory_order_relaxed)) return take;
  }
  return 0;
}

inline void give_threads(ArenaState& a, int n) {
  a.spare.fetch_add(n, std::memory_order_relaxed);
}

// Runs piece(i) for every i in [0, pieces): on the calling thread and on as many threads of
// the current arena as it has spare (at most pieces - 1), started here and joined here.
template <class Piece>
void run_pieces(size_t pieces, const Piece& piece) {
  if (pieces == 0) return;
  ArenaState& arena = current_arena();
  const int extra =
      take_threads(arena, int(std::min<size_t>(pieces - 1, size_t(arena.concurrency - 1))));
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto claim = [&] { return next.fetch_add(1, std::memory_order_relaxed); };
  auto work = [&] {
    const ArenaScope in(&arena);
    for (size_t i = claim(); i < pieces && !failed.load(std::memory_order_relaxed); i = claim()) {
      try {
        piece(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed.store(true, std::memory_order_relaxed);
      }
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(size_t(extra));
  try {
    for (int t = 0; t < extra; ++t) threads.emplace_back(work);
  } catch (...) {  // a thread that cannot start: the others and the caller do its share
    give_threads(arena, extra - int(threads.size()));
  }
  const int started = int(threads.size());
  work();
  for (std::thread& t : threads) t.join();
  give_threads(arena, started);
  if (error) std::rethrow_exception(error);
}

// A token no other thread of the process ever has (a thread id can be reused once its thread
// has ended, with no order TSan could see between the two threads' use of the same slot).
inline uint64_t thread_token() {
  static std::atomic<uint64_t> next{1};
  thread_local const uint64_t token = next.fetch_add(1, std::memory_order_relaxed);
  return token;
}

// An id no other enumerable_thread_specific of the process ever has.
inline uint64_t object_id() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

// This thread's last few (object id, T*) answers of enumerable_thread_specific::local().
struct LocalCache {
  static constexpr size_t kEntries = 4;  // a thread uses one or two at a time in glint
  uint64_t ids[kEntries] = {};
  void* values[kEntries] = {};
  size_t next = 0;
};
inline thread_local LocalCache t_local_cache;

}  // namespace detail

// [begin, end) with a grain size: parallel_for's pieces have at most `grainsize` values.
template <class Value>
class blocked_range {
 public:
  using const_iterator = Value;
  using size_type = size_t;
  blocked_range(Value begin, Value end, size_t grainsize = 1)
      : m_begin(begin), m_end(end), m_grainsize(std::max<size_t>(grainsize, 1)) {}
  Value begin() const { return m_begin; }
  Value end() const { return m_end; }
  size_t size() const { return m_end > m_begin ? size_t(m_end - m_begin) : 0; }
  bool empty() const { return !(m_begin < m_end); }
  size_t grainsize() const { return m_grainsize; }
  // The number of pieces parallel_for cuts it into, and the i-th of them.
  size_t piece_count() const { return (size() + m_grainsize - 1) / m_grainsize; }
  blocked_range piece(size_t i) const {
    const size_t first = i * m_grainsize;
    const size_t last = std::min(size(), first + m_grainsize);
    return blocked_range(Value(m_begin + first), Value(m_begin + last), m_grainsize);
  }

 private:
  Value m_begin, m_end;
  size_t m_grainsize;
};

// rows × cols; parallel_for's pieces are blocks of at most the two grain sizes.
template <class RowValue, class ColValue = RowValue>
class blocked_range2d {
 public:
  blocked_range2d(RowValue row_begin, RowValue row_end, size_t row_grainsize, ColValue col_begin,
                  ColValue col_end, size_t col_grainsize)
      : m_rows(row_begin, row_end, row_grainsize), m_cols(col_begin, col_end, col_grainsize) {}
  blocked_range2d(RowValue row_begin, RowValue row_end, ColValue col_begin, ColValue col_end)
      : m_rows(row_begin, row_end), m_cols(col_begin, col_end) {}
  blocked_range2d(const blocked_range<RowValue>& rows, const blocked_range<ColValue>& cols)
      : m_rows(rows), m_cols(cols) {}
  const blocked_range<RowValue>& rows() const { return m_rows; }
  const blocked_range<ColValue>& cols() const { return m_cols; }
  bool empty() const { return m_rows.empty() || m_cols.empty(); }

 private:
  blocked_range<RowValue> m_rows;
  blocked_range<ColValue> m_cols;
};

// body(i) for every i in [first, last).
template <class Index, class Function>
void parallel_for(Index first, Index last, const Function& f) {
  if (!(first < last)) return;
  detail::run_pieces(size_t(last - first), [&](size_t i) { f(Index(first + i)); });
}

// body(piece) for pieces covering `range`.
template <class Value, class Body>
void parallel_for(const blocked_range<Value>& range, const Body& body) {
  detail::run_pieces(range.piece_count(), [&](size_t i) { body(range.piece(i)); });
}

template <class RowValue, class ColValue, class Body>
void parallel_for(const blocked_range2d<RowValue, ColValue>& range, const Body& body) {
  const size_t cols = range.cols().piece_count();
  detail::run_pieces(range.rows().piece_count() * cols, [&](size_t i) {
    body(blocked_range2d<RowValue, ColValue>(range.rows().piece(i / cols),
                                             range.cols().piece(i % cols)));
  });
}

// A limit of `max_concurrency` threads (automatic: info::default_concurrency()) for the
// parallel_for calls inside execute().
class task_arena {
 public:
  static constexpr int automatic = -1;
  explicit task_arena(int max_concurrency = automatic)
      : m_state(max_concurrency > 0 ? max_concurrency : info::default_concurrency()) {}
  task_arena(const task_arena&) = delete;
  task_arena& operator=(const task_arena&) = delete;

  int max_concurrency() const { return m_state.concurrency; }

  template <class F>
  auto execute(F&& f) -> decltype(f()) {
    const detail::ArenaScope in(&m_state);
    return f();
  }

 private:
  detail::ArenaState m_state;
};

namespace this_task_arena {
inline int max_concurrency() {
  return detail::current_arena().concurrency;
}
}  // namespace this_task_arena

// One T per thread that calls local().
template <class T>
class enumerable_thread_specific {
 public:
  enumerable_thread_specific() = default;
  enumerable_thread_specific(const enumerable_thread_specific&) = delete;
  enumerable_thread_specific& operator=(const enumerable_thread_specific&) = delete;

  T& local() {
    detail::LocalCache& cache = detail::t_local_cache;
    for (size_t i = 0; i < detail::LocalCache::kEntries; ++i)
      if (cache.ids[i] == m_id) return *static_cast<T*>(cache.values[i]);
    T& value = find_or_make(detail::thread_token());
    cache.ids[cache.next] = m_id;
    cache.values[cache.next] = &value;
    cache.next = (cache.next + 1) % detail::LocalCache::kEntries;
    return value;
  }

 private:
  T& find_or_make(uint64_t token) {
    const std::lock_guard lock(m_mutex);
    for (auto& [owner, value] : m_values)
      if (owner == token) return *value;
    m_values.emplace_back(token, std::make_unique<T>());
    return *m_values.back().second;
  }

  const uint64_t m_id = detail::object_id();
  std::mutex m_mutex;
  std::vector<std::pair<uint64_t, std::unique_ptr<T> > > m_values;
};

// Does nothing: the stand-in gives every arena the threads it asks for.
class global_control {
 public:
  enum parameter { max_allowed_parallelism };
  global_control(parameter, size_t) {}
  global_control(const global_control&) = delete;
  global_control& operator=(const global_control&) = delete;
};

inline std::string runtime_version() {
  return "std::thread stand-in for oneTBB (GLINT_TSAN)";
}

}  // namespace glint::par

#endif  // GLINT_TSAN
