#pragma once
/// @file
/// The stiffness indices of a pose under the spherical robot's names: the engine's one table
/// (msa/robot/pose_indices.hpp), which every robot's PoseResults share.

#include "msa/robot/pose_indices.hpp"

namespace msa::spm {

using robot::computes_index;
using robot::find_pose_index;
using robot::index_defined;
using robot::index_unit;
using robot::larger_is_better;
using robot::pose_index_names;
using robot::pose_indices;
using robot::PoseIndex;
using robot::request_index;

}  // namespace msa::spm
