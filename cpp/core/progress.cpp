#include "openflipper/core/progress.h"

#include "openflipper/core/errors.h"

namespace of {

void Progress::check_cancel() const {
    if (cancel_requested()) throw Cancelled();
}

}  // namespace of
