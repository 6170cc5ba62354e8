#pragma once
// Which points of a fit are outliers: the Hampel identifier on the fit's residuals. A point is
// an outlier when its residual is further from the residuals' median than k robust standard
// deviations (1.4826 times the median absolute deviation, which a few wild points cannot
// inflate as they inflate an RMS) and further than an absolute floor, so that a fit whose
// points lie within a millimetre of it does not lose its tails.
#include <span>
#include <vector>

namespace fa {

struct OutlierRule {
    double k = 3.5;          // robust standard deviations (Hampel's customary 3 to 3.5)
    double floor = 0.005;    // metres: a point nearer its fit than this is never an outlier
    // At most this fraction of the points is left out. Beyond it the points do not follow the
    // model (the leg bent, the arm not straight), and that is for the fit's RMS check to say,
    // not for outlier rejection to hide.
    double maxFraction = 0.2;
};

// out_outlier[i] is set for each outlier (the largest residuals first, up to maxFraction).
// Returns how many. Fewer than 5 residuals: no outliers (no scale can be had).
int flagOutliers(std::span<const double> residuals, const OutlierRule& rule, std::vector<char>& out_outlier);

}  // namespace fa
