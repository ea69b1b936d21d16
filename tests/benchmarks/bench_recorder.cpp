// The SQLite session recorder over a 30-minute session at 1 kHz (1.8 M samples),
// committing every 200 samples (200 ms at 1 kHz), with the database's default
// durability (WAL, synchronous = FULL; NORMAL for comparison) on a real file. Reports write throughput,
// size on disk (database file after the WAL checkpoint on close) and the count
// read back (dropped = produced - read back must be 0).
//
//   cmake --build build/release --target bench_recorder && build/release/tests/benchmarks/bench_recorder
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sample_reader.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/sqlite_session_sink.hpp"

namespace {

using namespace ulel::database;
using ulel::session::TelemetrySample;

constexpr std::uint64_t kSamples = 30ULL * 60ULL * 1000ULL;  // 30 min at 1 kHz
constexpr std::size_t kPerCommit = 200;                      // 200 ms worth

TelemetrySample sampleAt(std::uint64_t k) {
  TelemetrySample s;
  s.cycle = k;
  s.t_s = static_cast<double>(k) * 1e-3;
  s.phase = ulel::session::Phase::Exercise;
  for (std::size_t j = 0; j < 3; ++j) {
    const double a = 0.5 * static_cast<double>(j + 1) * s.t_s;
    s.q_rad[j] = 0.8 * std::sin(a);
    s.qd_rad[j] = 0.8 * std::sin(a + 0.01);
    s.u_Nm[j] = 3.0 * std::cos(a);
    s.tau_h_hat_Nm[j] = 0.2 * std::sin(3.0 * a);
  }
  return s;
}

void BM_Record30MinSession(benchmark::State& state) {
  const double stored_rate_hz = static_cast<double>(state.range(0));
  const auto encoding = static_cast<SampleEncoding>(state.range(1));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ulel_bench_recorder_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bench.db").string();
  std::vector<TelemetrySample> batch(kPerCommit);
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove(path);
    std::int64_t id = 0;
    double seconds = 0.0;
    {
      DatabaseOptions options;
      options.synchronous = state.range(2) != 0 ? Synchronous::Full : Synchronous::Normal;
      Database db(path, options);
      PatientData p;
      p.identifier = "BENCH";
      p.name = "Bench Patient";
      const std::int64_t patient = PatientRepository(db).add(p);
      ProtocolStore(db).add("bench", "Bench", "{}");
      NewSession s;
      s.patient_id = patient;
      s.protocol_id = "bench";
      s.stored_rate_hz = stored_rate_hz;
      s.encoding = encoding;
      id = SessionRepository(db).create(s);
      SqliteSessionSink sink(db, id);
      state.ResumeTiming();
      const auto start = std::chrono::steady_clock::now();
      for (std::uint64_t k = 0; k < kSamples;) {
        for (auto& sample : batch) sample = sampleAt(k++);
        sink.writeSamples(batch.data(), batch.size());
        sink.commit();
      }
      ulel::session::SessionSummary summary;
      summary.duration_s = static_cast<double>(kSamples) * 1e-3;
      summary.samples = kSamples;
      sink.finish(summary);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      state.PauseTiming();
    }  // close: WAL checkpointed into the database file
    const double size_mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    Database db(path);
    const auto t0 = std::chrono::steady_clock::now();
    const auto samples = readSessionSamples(db, id);
    const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto expected = static_cast<double>(kSamples) * stored_rate_hz / 1000.0;
    state.counters["samples_written_per_s"] = static_cast<double>(kSamples) / seconds;
    state.counters["size_on_disk_MB"] = size_mb;
    state.counters["samples_read_back"] = static_cast<double>(samples.size());
    state.counters["dropped"] = expected - static_cast<double>(samples.size());
    state.counters["read_back_s"] = read_s;
    state.ResumeTiming();
  }
  std::filesystem::remove_all(dir);
}

// Args: stored rate (Hz), encoding (1 float32, 2 float64), synchronous (1 FULL = default, 0 NORMAL).
BENCHMARK(BM_Record30MinSession)
    ->ArgNames({"stored_Hz", "encoding", "sync_full"})
    ->Args({1000, 1, 1})
    ->Args({100, 1, 1})
    ->Args({1000, 2, 1})
    ->Args({1000, 1, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
