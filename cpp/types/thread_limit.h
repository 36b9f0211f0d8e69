#pragma once
// The most threads the project's parallel runtime (TBB) may use in this
// process. Batch workers that share a machine cap themselves so that N
// workers on N cores do not each start N threads.
namespace of {

// Caps TBB at n threads (n >= 1) for the rest of the process, or lifts the
// cap with n = 0. Throws InvalidInput for n < 0.
void set_thread_limit(int n);
// The threads TBB may use now (the cap, or the machine's concurrency).
int thread_limit();

}  // namespace of
