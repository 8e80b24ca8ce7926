#pragma once
// A placement refined against a trained texture model: the exhaustive search (paper §5.1)
// minimising Eq. 4 from a fit that only places the mesh (a detection, landmarks). `candide
// track --model-dir` refines its start frame so, `candide eval` its detect and haar starts,
// and a re-detection after a lost frame (track/redetector.h) its restart. Always Eq. 4, the
// track's error kind aside: a start frame has no previous frame for Eq. 7.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "candide/adapt/adapter.h"
#include "candide/adapt/exhaustive_search.h"
#include "candide/track/tracking_models.h"

namespace candide {

// `b` refined on the grey frame `gray` by the search of `settings` (its error kind set to
// Eq. 4) with `error`'s texture model; the result's b and evaluations.
AdaptResult refine_placement(TextureError& error, ExhaustiveSettings settings, const cv::Mat& gray,
                             const Eigen::VectorXd& b);

// The same against `models` (which must hold a texture model) with models.settings.exhaustive.
AdaptResult refine_start(const TrackingModels& models, const cv::Mat& gray, const Eigen::VectorXd& b);

}  // namespace candide
