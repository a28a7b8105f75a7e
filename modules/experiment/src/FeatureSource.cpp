#include "tfservo/experiment/FeatureSource.h"

#include <tfservo/core/random.h>
#include <tfservo/experiment/ExperimentConfig.h>

namespace tfservo::experiment
{
SimulatedSource::SimulatedSource(const ExperimentConfig& c, const Eigen::Isometry3d& fMc_init)
	: target_(c.target),
	  fMc_init_(fMc_init),
	  extractor_(c.camera, c.target, c.features, c.experiment.seed),
	  drop_rate_(c.experiment.frame_drop_rate),
	  drops_(seededStream(c.experiment.seed, 0xd5u))
{}

const vision::FeatureMeasurement& SimulatedSource::measure(const SensingContext& at)
{
	fMt_ = target_.poseInBase(fMc_init_, at.t);
	const vision::FeatureMeasurement& m = extractor_.measure(at.fMc.inverse() * fMt_);
	if (drop_rate_ > 0 && std::uniform_real_distribution<double>(0.0, 1.0)(drops_) < drop_rate_) return dropped_;
	return m;
}

}  // namespace tfservo::experiment
