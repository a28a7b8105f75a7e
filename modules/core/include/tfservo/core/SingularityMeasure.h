#pragma once
/// Which measure of the distance to a kinematic singularity the singularity
/// cost of eq. (19)-(22) reads: the robot computes it with its gradient.

#include <tfservo/core/enum_names.h>

namespace tfservo
{
enum class SingularityMeasure
{
	Det,  ///< det J, the paper's (6 joints only: J is square)
	Manipulability	///< Yoshikawa's w = sqrt(det(J J^T)), any joint count; |det J| for 6 joints
};
constexpr EnumTable<SingularityMeasure, 2> enumNames(SingularityMeasure)
{
	return {{{SingularityMeasure::Det, "det"}, {SingularityMeasure::Manipulability, "manipulability"}}};
}

}  // namespace tfservo
