#include <cmath>
#include <string>

#include "inkrig/io/outline_file.h"

namespace inkrig::io {

Result<void> ReadOptions::validate() const {
    if (rasterSize < 16 || rasterSize > 16384)
        return fail(ErrorCode::InvalidParameter, "rasterSize is " + std::to_string(rasterSize) +
                                                     "; it must be between 16 and 16384 pixels");
    if (!(minSpeckFraction >= 0.0 && minSpeckFraction < 1.0))
        return fail(ErrorCode::InvalidParameter,
                    "minSpeckFraction must be at least 0 and below 1 (a fraction of the largest "
                    "piece's area)");
    if (!(simplifyTolerance >= 0.0 && simplifyTolerance <= 10.0))
        return fail(ErrorCode::InvalidParameter,
                    "simplifyTolerance must be between 0 and 10 pixels");
    if (!(backgroundTolerance > 0.0 && backgroundTolerance < 1.0))
        return fail(ErrorCode::InvalidParameter,
                    "backgroundTolerance must be above 0 and below 1 (a fraction of full "
                    "intensity)");
    return {};
}

}  // namespace inkrig::io
