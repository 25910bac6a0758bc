// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digProgressHooks.h
 * @brief How an algorithm of the suite reports progress and learns that it must stop.
 *
 * The algorithms take the hooks as plain functions, so that they depend on no pipeline: a VTK
 * filter passes its own progress and abort (dig::FilterProgress, digPipelineHelpers.h), a plain
 * C++ caller passes its own or none.
 */
#ifndef digProgressHooks_h
#define digProgressHooks_h

#include <functional>

namespace dig
{

/// Progress and abort, called from the thread that runs the algorithm.
struct ProgressHooks
{
  std::function<void(double)> Report;
  std::function<bool()> Abort;

  void Progress(double p) const
  {
    if (this->Report)
    {
      this->Report(p);
    }
  }
  bool Aborted() const { return this->Abort && this->Abort(); }
};

} // namespace dig

#endif
