#include "cli/run_index_build.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "cli/progress_bar.h"

namespace keypose::cli {

Result<BuildCounts> run_index_build(ArchiveDb& db, const std::vector<ArchiveInput>& inputs,
                                    const IndexRunOptions& options, int jobs, const std::atomic<bool>& stop) {
  auto stored = db.stored_states();
  if (!stored) return stored.error();
  const int total = static_cast<int>(inputs.size());
  const int workers_wanted = std::max(1, std::min(jobs, total));

  std::mutex mutex;
  std::condition_variable ready, room;
  std::deque<IndexOutcome> done;
  std::atomic<int> next{0};
  std::atomic<bool> abort{false};  // the writer failed: nothing more is worth analysing
  int running = workers_wanted;
  // A few results may wait for the writer; more would only hold memory.
  const std::size_t max_waiting = 2 * static_cast<std::size_t>(workers_wanted);

  auto work = [&] {
    for (int i = next++; i < total && !stop && !abort; i = next++) {
      IndexOutcome outcome = index_take_file(inputs[i], options, *stored);
      std::unique_lock<std::mutex> lock(mutex);
      room.wait(lock, [&] { return done.size() < max_waiting || abort; });
      done.push_back(std::move(outcome));
      ready.notify_one();
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    ready.notify_one();
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < workers_wanted; ++j) workers.emplace_back(work);

  BuildCounts counts;
  ProgressBar progress(total, "takes");
  std::optional<Error> write_error;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return !done.empty() || running == 0; });
    if (done.empty()) break;
    IndexOutcome outcome = std::move(done.front());
    done.pop_front();
    room.notify_one();
    lock.unlock();
    if (write_error) continue;  // drain what the workers still hand over
    Result<bool> written = true;
    if (outcome.kind == IndexOutcome::Kind::kIndexed) {
      written = db.write_take(outcome.take);
      ++counts.indexed;
      counts.keyposes += static_cast<long long>(outcome.take.keyposes.size());
    } else if (outcome.kind == IndexOutcome::Kind::kFailed) {
      written = db.write_error(outcome.error);
      ++counts.failed;
    } else if (outcome.kind == IndexOutcome::Kind::kNotATake) {
      ++counts.not_takes;
    } else {
      ++counts.skipped;
    }
    if (!written) {
      write_error = written.error();
      abort = true;
      room.notify_all();
    }
    progress.update(counts.indexed + counts.skipped + counts.failed + counts.not_takes,
                    std::to_string(counts.indexed) + " indexed, " + std::to_string(counts.skipped) +
                        " skipped, " + std::to_string(counts.failed) + " failed");
  }
  for (auto& w : workers) w.join();
  progress.finish(counts.indexed + counts.skipped + counts.failed + counts.not_takes,
                  std::to_string(counts.indexed) + " indexed, " + std::to_string(counts.skipped) +
                      " skipped, " + std::to_string(counts.failed) + " failed");
  if (write_error) return *write_error;
  counts.interrupted = stop && counts.indexed + counts.skipped + counts.failed + counts.not_takes < total;
  return counts;
}

}  // namespace keypose::cli
