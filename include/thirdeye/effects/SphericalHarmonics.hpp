// SphericalHarmonics: second-order (9-coefficient) real spherical harmonics
// of an environment's radiance, per colour channel — projected from the six
// faces of an environment cube, turned into the irradiance a diffuse surface
// of normal n receives (Ramamoorthi & Hanrahan 2001) and into the dominant
// light direction (the direction of the first-order band, Sloan 2008).
//
// Basis order: Y00; Y1-1 (y), Y10 (z), Y11 (x); Y2-2 (xy), Y2-1 (yz),
// Y20 (3z^2-1), Y21 (xz), Y22 (x^2-y^2). Directions are in the frame of
// the cube (OpenGL camera frame for EnvironmentFaces).
//
//   te::Sh9 sh = te::projectCube(env.faces());     // faces: 8-bit or float BGR
//   glm::vec3 ambient = te::irradiance(sh, n) / pi; // radiance-like, = L for a uniform L
//   glm::vec3 toLight = te::dominantDirection(sh);
#pragma once

#include <array>
#include <glm/vec3.hpp>
#include <opencv2/core/mat.hpp>

namespace te {

/// Second-order spherical harmonics of an RGB function on the sphere: nine
/// coefficients per channel (bands 0, 1, 2).
struct Sh9 {
    std::array<glm::vec3, 9> c{}; ///< RGB coefficients

    /// Adds `o` coefficient by coefficient.
    Sh9& operator+=(const Sh9& o) {
        for (std::size_t i = 0; i < c.size(); ++i)
            c[i] += o.c[i];
        return *this;
    }
    /// Every coefficient times `s`.
    Sh9 operator*(float s) const {
        Sh9 r = *this;
        for (auto& v : r.c)
            v *= s;
        return r;
    }
};

/// The nine basis functions at unit direction `d`.
std::array<float, 9> shBasis(const glm::vec3& d);
/// Projects the radiance of six cube faces (OpenGL layout, +X..-Z; 8-bit
/// values read as 0..1, float as is; BGR or grey) onto the basis.
Sh9 projectCube(const std::array<cv::Mat, 6>& faces);
/// Radiance reconstructed from the coefficients in direction `d`.
glm::vec3 evaluate(const Sh9& sh, const glm::vec3& d);
/// Irradiance at a surface of unit normal `n` (cosine-convolved).
glm::vec3 irradiance(const Sh9& sh, const glm::vec3& n);
/// Unit direction of the first-order band of the luminance: towards where
/// most light comes from. (0, 0, 0) when the band vanishes.
glm::vec3 dominantDirection(const Sh9& sh);
/// How directional the light is, 0..1: the length of the luminance's
/// first-order band relative to what a single point light gives (1); 0 for
/// a uniform environment. A confidence for dominantDirection().
float directionality(const Sh9& sh);

} // namespace te
