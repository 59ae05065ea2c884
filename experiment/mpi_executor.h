#pragma once
// Sweeps over the ranks of an MPI job (Open MPI). The only unit that includes
// <mpi.h>; built as the optional target anticipate_mpi (CMake option ANTICIPATE_MPI,
// on where Open MPI is found).
//
// Rank 0 leads: it broadcasts each batch of specs, hands out run indices one at a
// time to whichever thread of whichever rank asks next (dynamic scheduling: a long
// run never holds up the others), runs specs on its own threads too, and receives
// the finished records (serialized as JSON) from the other ranks. Its sink gets the
// records in spec order, from one thread at a time, exactly as with ThreadExecutor;
// records differ from the serial executor's only in the layout fields (times,
// worker, rank, host).
#include <string>

#include "experiment/executor.h"

namespace anticipate::experiment {

// MPI_Init_thread (asking for MPI_THREAD_SERIALIZED, so that several threads of a
// rank may take turns at MPI) on construction, MPI_Finalize on destruction. One per
// process, on the main thread.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool threads_ok() const { return threads_ok_; }  // MPI_THREAD_SERIALIZED provided
  // Ends the whole job (every rank) with `code`: for an error on one rank while the
  // others wait for it.
  [[noreturn]] void Abort(int code);

 private:
  int rank_ = 0, size_ = 1;
  bool threads_ok_ = false;
};

class MpiExecutor final : public Executor {
 public:
  // `threads` runs at once on every rank (1..256; > 1 needs threads_ok(), else
  // std::invalid_argument). The session must outlive the executor.
  MpiExecutor(MpiSession& session, int threads);
  // Rank 0 only (std::logic_error elsewhere): runs one batch over every rank.
  SweepResult Run(const std::vector<RunSpec>& specs, const RunFunction& run, const RecordSink& sink = {}) override;
  // Ranks > 0: runs the batches rank 0 sends until it calls Finish().
  void Serve(const RunFunction& run);
  // Rank 0: tells the other ranks that no batch follows (their Serve returns).
  void Finish();

 private:
  MpiSession& session_;
  int threads_;
};

}  // namespace anticipate::experiment
