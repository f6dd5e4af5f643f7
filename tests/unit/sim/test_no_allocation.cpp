// The step loop allocates nothing: after the first step, simulate() makes no heap allocation,
// whatever the model, integrator or control mode, and a run that streams its CSV allocates the
// same number of times however long it is (memory stays flat with run length).
//
// Every allocation of the test program is counted: all forms of global operator new, and (except
// under a sanitizer, which owns malloc) malloc, calloc and realloc, which Eigen's dynamic-size
// types and C libraries use. The counter is only read, never reset, so concurrent or earlier
// allocations cannot hide one: each check compares two readings taken inside one run.
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <vector>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/io/csv_writer.hpp"
#include "tiltsim/io/timeseries.hpp"
#include "tiltsim/sim/simulation.hpp"

namespace {

std::atomic<long> g_allocations{0};

void count_allocation() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
long allocations() { return g_allocations.load(std::memory_order_relaxed); }

void* checked(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace

// ---- global operator new, every form (delete needs no counting: it only pairs with these) ----
void* operator new(std::size_t n) {
  count_allocation();
  return checked(std::malloc(n == 0 ? 1 : n));
}
void* operator new[](std::size_t n) {
  count_allocation();
  return checked(std::malloc(n == 0 ? 1 : n));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  count_allocation();
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  count_allocation();
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  count_allocation();
  const std::size_t align = static_cast<std::size_t>(a);
  return checked(std::aligned_alloc(align, (n + align - 1) / align * align));
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  count_allocation();
  const std::size_t align = static_cast<std::size_t>(a);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t& t) noexcept {
  return operator new(n, a, t);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

// ---- malloc family (glibc): count, then forward to glibc's own allocator ----
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TILTSIM_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define TILTSIM_COUNT_MALLOC 0
#endif
#endif
#if !defined(TILTSIM_COUNT_MALLOC) && defined(__GLIBC__)
#define TILTSIM_COUNT_MALLOC 1
#endif

#if TILTSIM_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t n);
void* __libc_calloc(std::size_t count, std::size_t n);
void* __libc_realloc(void* p, std::size_t n);
void* malloc(std::size_t n) {
  count_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
  count_allocation();
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
  count_allocation();
  return __libc_realloc(p, n);
}
}
#endif

namespace {

using tiltsim::ClosedLoop;
using tiltsim::Integrator;
using tiltsim::Sample;
using tiltsim::SampleSink;
using tiltsim::Scenario;

Scenario load(const char* name) {
  return tiltsim::load_scenario(std::string(TILTSIM_SOURCE_DIR) + "/scenarios/" + name);
}

// Keeps nothing; reads the allocation counter at the first and at every later sample.
class CountingSink : public SampleSink {
 public:
  void write(const Sample& /*sample*/) override {
    const long now = allocations();
    if (samples_ == 0) at_first_ = now;
    at_last_ = now;
    ++samples_;
  }
  long samples() const { return samples_; }
  long allocations_after_first() const { return at_last_ - at_first_; }

 private:
  long samples_ = 0;
  long at_first_ = 0;
  long at_last_ = 0;
};

// Like CountingSink, but allocates at every sample: the negative control that shows the counting
// sees an allocation made inside the loop.
class AllocatingSink : public CountingSink {
 public:
  void write(const Sample& sample) override {
    kept_.emplace_back(new double(sample.t));  // one operator new per sample
    CountingSink::write(sample);
  }
  ~AllocatingSink() override {
    for (double* p : kept_) delete p;
  }

 private:
  std::vector<double*> kept_;
};

}  // namespace

TEST_CASE("the allocation counter sees an allocation made inside the step loop") {
  Scenario scenario = load("hover.yaml");
  scenario.output.every = 1;
  AllocatingSink sink;
  const tiltsim::RunResult result = tiltsim::simulate(scenario, sink);
  // One new double per sample after the first, plus the vector's growth: at least one per step.
  REQUIRE(sink.samples() == result.steps_completed + 1);
  REQUIRE(sink.allocations_after_first() >= sink.samples() - 1);
}

#if TILTSIM_COUNT_MALLOC
TEST_CASE("the allocation counter sees malloc") {
  const long before = allocations();
  void* volatile p = std::malloc(64);
  std::free(p);
  REQUIRE(allocations() > before);
}
#endif

TEST_CASE("simulate() allocates nothing after the first step") {
  const char* name = GENERATE("paper_pitch18.yaml", "roll_hover.yaml", "open_loop_climb.yaml",
                              "fullpose_paper_pitch18.yaml");
  const Integrator integrator = GENERATE(Integrator::kEuler, Integrator::kRk4);
  Scenario scenario = load(name);
  scenario.sim.integrator = integrator;
  scenario.output.every = 1;  // a sample, hence a reading, at every step
  CountingSink sink;
  const tiltsim::RunResult result = tiltsim::simulate(scenario, sink);
  INFO(name << ", integrator " << tiltsim::integrator_name(integrator));
  REQUIRE_FALSE(result.failure);
  REQUIRE(sink.samples() == result.steps_completed + 1);
  REQUIRE(sink.allocations_after_first() == 0);
}

TEST_CASE("a run streaming its CSV allocates the same however long it is") {
  // The CSV buffer grows to its flush size during the first rows and is reused after that, so the
  // count is set by the buffer, not by the number of rows.
  auto allocations_of_run = [](double duration) {
    Scenario scenario = load("paper_pitch18.yaml");
    scenario.sim.duration = duration;  // the reference holds after t = 9 s
    std::FILE* file = std::tmpfile();
    REQUIRE(file != nullptr);
    long count = 0;
    {
      tiltsim::CsvWriter writer(file, "(temporary)");
      tiltsim::TimeseriesSink sink(writer, true);
      const long before = allocations();
      const tiltsim::RunResult result = tiltsim::simulate(scenario, sink);
      writer.flush();
      count = allocations() - before;
      REQUIRE_FALSE(result.failure);
    }
    std::fclose(file);
    return count;
  };
  const long short_run = allocations_of_run(12.0);  // 12,001 rows, ~5 MB of CSV
  const long long_run = allocations_of_run(60.0);   // 60,001 rows, ~25 MB of CSV
  REQUIRE(long_run == short_run);
}
