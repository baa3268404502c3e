#pragma once
/// @file
/// The stiffness indices of a pose under the spherical robot's names: the engine's one table
/// (msa/engine/pose_indices.hpp), which every robot's PoseResults share.

#include "msa/engine/pose_indices.hpp"

namespace msa::spm {

using engine::computes_index;
using engine::find_pose_index;
using engine::index_defined;
using engine::index_unit;
using engine::larger_is_better;
using engine::pose_index_names;
using engine::pose_indices;
using engine::PoseIndex;
using engine::request_index;

}  // namespace msa::spm
