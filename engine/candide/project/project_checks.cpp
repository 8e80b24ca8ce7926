#include "candide/project/project_checks.h"

#include <filesystem>

#include "candide/util/input_error.h"

namespace candide {

namespace fs = std::filesystem;

std::string path_beside_project(const std::string& project_path, const std::string& stored) {
  std::error_code ec;
  if (stored.empty() || fs::path(stored).is_absolute() || fs::exists(stored, ec)) return stored;
  return (fs::path(project_path).parent_path() / stored).string();
}

std::string project_model_path(const std::string& project_path, const Project& project, const std::string& requested,
                               const std::string& fallback) {
  if (!requested.empty()) return requested;
  const std::string own = path_beside_project(project_path, project.model_path);
  std::error_code ec;
  if (!own.empty() && fs::exists(own, ec)) return own;
  return fallback;
}

void check_project_model(const Project& project, const std::string& project_path, const std::string& model_path) {
  if (!project.model_sha256.empty() && project.model_sha256 != sha256_of_file(model_path))
    throw InputError("The project '" + project_path + "' was made with a different model file than '" + model_path + "'.");
}

void check_project_media(const Project& project, const std::string& project_path, const std::string& media_path,
                         int frame_count, const std::string& media_hash) {
  if (!project.media_hash.empty() && project.media_hash != media_hash)
    throw InputError("The project '" + project_path + "' belongs to other media ('" + project.media_path + "'), not to '" +
                     media_path + "'.");
  if (frame_count >= 0 && project.media_frame_count != frame_count)
    throw InputError("The project '" + project_path + "' expects " + std::to_string(project.media_frame_count) +
                     " frames, but '" + media_path + "' has " + std::to_string(frame_count) + ".");
}

}  // namespace candide
