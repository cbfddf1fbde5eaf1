// Caches gettid for Fast DDS. Debian 12 builds Fast DDS 2.9 without NDEBUG,
// so the debug-only checks `assert(get_mutex_owner() == get_thread_id())` in
// its WriterProxy run for every sample a reliable reader receives, and each
// get_thread_id() is a `syscall(__NR_gettid)`: 9-14 % of a node process's CPU
// in the 15-process lockstep run (perf). A node executable that links this
// object defines `syscall`, which the dynamic linker then binds for the
// shared libraries too; it answers gettid from a per-thread cache and passes
// every other call on to the C library's unchanged.
#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdarg>

namespace {

using SyscallFn = long (*)(long, ...);

SyscallFn libc_syscall() {
  static const SyscallFn real = reinterpret_cast<SyscallFn>(dlsym(RTLD_NEXT, "syscall"));
  return real;
}

// A forked child's thread has a new id: the cache is valid for one generation.
std::atomic<unsigned> fork_generation{0};
void on_fork_child() { fork_generation.fetch_add(1); }
[[maybe_unused]] const int atfork_registered = pthread_atfork(nullptr, nullptr, on_fork_child);

struct CachedTid {
  long tid = -1;
  unsigned generation = 0;
};

}  // namespace

extern "C" long syscall(long number, ...) {
  if (number == SYS_gettid) {
    thread_local CachedTid cached;
    const unsigned generation = fork_generation.load(std::memory_order_relaxed);
    if (cached.tid < 0 || cached.generation != generation) cached = {static_cast<long>(gettid()), generation};
    return cached.tid;
  }
  // Every Linux system call takes at most six register arguments; passing
  // six whatever the call is what the C library's own syscall() does.
  va_list ap;
  va_start(ap, number);
  long a[6];
  for (long& x : a) x = va_arg(ap, long);
  va_end(ap);
  return libc_syscall()(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}
