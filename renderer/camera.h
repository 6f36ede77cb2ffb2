// Pinhole or thin-lens camera. The image plane sits at distance d (in pixels)
// so that one pixel has area 1 there (SmallVCM): the density of a camera
// direction per unit pixel area is p_w = d^2 / cos^3(theta) (theta to the
// optical axis), and the sensor importance of a thin lens of area A is
// We = d^2 / (A cos^4 theta). A pinhole's lens is a delta: t = 0 is impossible.
#pragma once
#include "vecmath.h"

namespace pl {

struct CameraRay {
    Vec3 lensPoint{0.f}, dir{0.f};
    float cosAtCamera = 1.f;  // cos(theta) of dir with the optical axis
    float pdfDirW = 0.f;      // per unit pixel area, solid angle
};

class Camera {
public:
    Camera() = default;
    // fovXDeg: horizontal field of view; lensRadius 0 = pinhole.
    Camera(const Vec3& position, const Vec3& forward, const Vec3& up, float fovXDeg, int width, int height,
           float lensRadius = 0.f, float focusDistance = 1.f);

    int width() const { return width_; }
    int height() const { return height_; }
    const Vec3& position() const { return position_; }
    const Vec3& forward() const { return forward_; }
    const Vec3& up() const { return up_; }
    const Vec3& right() const { return right_; }
    float fovX() const { return fovXDeg_; }
    float lensRadius() const { return lensRadius_; }
    float focusDistance() const { return focusDistance_; }
    float imagePlaneDistance() const { return imagePlaneDist_; }
    bool isPinhole() const { return lensRadius_ <= 0.f; }
    float lensArea() const { return kPi * lensRadius_ * lensRadius_; }
    float lensPdfA() const { return isPinhole() ? 1.f : 1.f / lensArea(); }  // pinhole: delta, weight 1

    // A copy with another resolution, the same field of view.
    Camera withSize(int width, int height) const;

    Vec3 sampleLens(float u1, float u2) const;
    CameraRay generateRay(float rasterX, float rasterY, float u1, float u2) const;
    // Raster position of the ray from `lensPoint` to `p`; false when behind or outside.
    bool rasterPosition(const Vec3& lensPoint, const Vec3& p, Vec2& raster) const;
    // p_w per unit pixel area for a direction with cosine `cosTheta` to the axis.
    float pdfDirW(float cosTheta) const { return imagePlaneDist_ * imagePlaneDist_ / (cosTheta * cosTheta * cosTheta); }
    // We of a thin lens (not for a pinhole).
    float importance(float cosTheta) const { return pdfDirW(cosTheta) / (cosTheta * lensArea()); }
    // Light subpaths: does the segment o + t dir, t in (0, tMax), hit the lens
    // from the front? Returns the hit distance or -1.
    float intersectLens(const Vec3& o, const Vec3& dir, float tMax) const;

private:
    Vec3 position_{0.f}, forward_{0.f, 0.f, 1.f}, up_{0.f, 1.f, 0.f}, right_{1.f, 0.f, 0.f};
    float fovXDeg_ = 45.f;
    int width_ = 1, height_ = 1;
    float lensRadius_ = 0.f, focusDistance_ = 1.f;
    float imagePlaneDist_ = 1.f;
};

}  // namespace pl
