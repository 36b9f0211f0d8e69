#pragma once
// Progress: what a long-running function sees of its job: report progress
// in 0..1 and poll for cancellation. The job system implements it.
#include <string>

namespace of {

class Progress {
public:
    virtual ~Progress() = default;
    virtual void report(double fraction, const std::string& stage = {}) = 0;
    virtual bool cancel_requested() const = 0;
    // Throws of::Cancelled when cancellation was requested.
    void check_cancel() const;
};

// A Progress that ignores reports and is never cancelled.
class NullProgress : public Progress {
public:
    void report(double, const std::string&) override {}
    bool cancel_requested() const override { return false; }
};

}  // namespace of
