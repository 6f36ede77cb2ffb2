// A parsed glTF model -> the renderer's Scene: the node tree of the chosen
// glTF scene (TRS or matrix transforms, instances), materials, analytic
// spheres from node extras, KHR_lights_punctual lights, the camera.
//
// Units (README "Units"): glTF's photometric units are converted at a
// luminous efficacy of 683 lm/W, the same factor as Blender's exporter:
//   point/spot intensity [cd = lm/sr] / 683 = renderer intensity I [W/sr],
//   directional [lux = lm/m^2] / 683        = renderer irradiance E [W/m^2];
// emissive radiance (emissiveFactor x emissive_strength) is taken as the
// renderer's radiance Le unchanged.
#pragma once
#include <string>
#include <vector>
#include "gltf_extras.h"
#include "renderer/scene.h"

namespace pl::scenes::gltf {

constexpr double kLumensPerWatt = 683.0;

// `camera`: the name of a camera (or of its node); empty = the first one met.
// `fileStem` names the scene when its extras do not.
Scene convertModel(const tinygltf::Model& model, const std::string& camera, const std::string& fileStem,
                   std::vector<std::string>& warnings);

}  // namespace pl::scenes::gltf
