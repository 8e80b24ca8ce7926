// The texture model and AAM trained in the GUI live beside the project, so a reopened
// project tracks with the models it was corrected with (README, "The annotation GUI").
// The folder is named by its content: a saved project never points at models trained
// after it was saved, and training again never rewrites a folder a project names.
#include <filesystem>
#include <unistd.h>

#include "gui/studio_app.h"
#include "candide/io/project_file.h"
#include "candide/util/input_error.h"

namespace candide::gui {

namespace fs = std::filesystem;

void StudioApp::keep_trained_models() {
  if (!trained_) return;
  const fs::path project = fs::absolute(session_->project_path);
  const fs::path folder = project.parent_path();
  const fs::path partial = folder / (project.stem().string() + ".models.partial-" + std::to_string(::getpid()));
  std::error_code ec;
  try {
    fs::remove_all(partial, ec);
    fs::create_directories(partial);
    trained_->save(partial.string());
    const std::string id = sha256_of_file((partial / "texture.bin").string()).substr(0, 12);
    const fs::path kept = folder / (project.stem().string() + ".models-" + id);
    if (fs::exists(kept, ec)) fs::remove_all(partial, ec);  // the same models, kept before
    else fs::rename(partial, kept);
    session_->trained_models_dir = kept.string();
    session_->mark_unsaved();
  } catch (const std::exception& e) {
    fs::remove_all(partial, ec);
    set_status(std::string("The trained models are used in this session only: they could not be kept beside the "
                           "project (") + e.what() + ").");
  }
}

void StudioApp::reopen_trained_models() {
  trained_.reset();
  if (session_->trained_models_dir.empty()) return;
  try {
    auto models = std::make_shared<TrackingModels>(session_->model(), session_->settings());
    models->basis.set_shape_parameters(session_->basis().shape_parameters());
    models->load(session_->trained_models_dir);
    trained_ = std::move(models);
  } catch (const std::exception& e) {
    set_status(std::string("Opened without the project's trained models: ") + e.what() + " Train again from the key frames.");
    session_->trained_models_dir.clear();
  }
}

}  // namespace candide::gui
