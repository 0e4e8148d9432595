// OpenCV's lens model (k1 k2 p1 p2 [k3 [k4 k5 k6]]) on normalised image
// coordinates, forward and inverse (private). The inverse is solved by
// Newton's method to 1e-12, so rays built from it agree with
// cv::projectPoints to far below a pixel.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>

namespace te::detail {

struct Distortion {
    double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0, k4 = 0, k5 = 0, k6 = 0;
    bool none = true;

    static Distortion from(const cv::Mat& coefficients) {
        Distortion d;
        cv::Mat c;
        coefficients.convertTo(c, CV_64F);
        c = c.reshape(1, 1);
        double* k[8] = {&d.k1, &d.k2, &d.p1, &d.p2, &d.k3, &d.k4, &d.k5, &d.k6};
        for (int i = 0; i < c.cols && i < 8; ++i)
            *k[i] = c.at<double>(0, i);
        d.none = d.k1 == 0 && d.k2 == 0 && d.p1 == 0 && d.p2 == 0 && d.k3 == 0 && d.k4 == 0 &&
                 d.k5 == 0 && d.k6 == 0;
        return d;
    }

    void apply(double x, double y, double& xd, double& yd) const {
        const double r2 = x * x + y * y;
        const double radial =
            (1 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1 + r2 * (k4 + r2 * (k5 + r2 * k6)));
        xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
        yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    }

    /// Solves apply(x, y) == (xd, yd) starting from (x, y); false when the
    /// model has no invertible solution there (outside its valid field).
    bool invert(double xd, double yd, double& x, double& y) const {
        if (none) {
            x = xd;
            y = yd;
            return true;
        }
        for (int it = 0; it < 30; ++it) {
            const double r2 = x * x + y * y;
            const double num = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
            const double den = 1 + r2 * (k4 + r2 * (k5 + r2 * k6));
            const double radial = num / den;
            const double dnum = k1 + r2 * (2 * k2 + 3 * k3 * r2);
            const double dden = k4 + r2 * (2 * k5 + 3 * k6 * r2);
            const double drad = (dnum * den - num * dden) / (den * den); // d radial / d r2
            const double fx = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x) - xd;
            const double fy = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y - yd;
            const double jxx = radial + 2 * x * x * drad + 2 * p1 * y + 6 * p2 * x;
            const double jxy = 2 * x * y * drad + 2 * p1 * x + 2 * p2 * y;
            const double jyx = jxy;
            const double jyy = radial + 2 * y * y * drad + 6 * p1 * y + 2 * p2 * x;
            const double det = jxx * jyy - jxy * jyx;
            if (!(det > 1e-9) || !(radial > 0))
                return false; // folded or degenerate
            if (std::abs(fx) < 1e-13 && std::abs(fy) < 1e-13)
                return true;
            x -= (jyy * fx - jxy * fy) / det;
            y -= (jxx * fy - jyx * fx) / det;
            if (!std::isfinite(x) || !std::isfinite(y) || x * x + y * y > 1e4)
                return false;
        }
        double cx, cy;
        apply(x, y, cx, cy);
        return std::abs(cx - xd) < 1e-10 && std::abs(cy - yd) < 1e-10;
    }
};

} // namespace te::detail
