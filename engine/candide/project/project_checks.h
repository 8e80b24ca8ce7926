#pragma once
// Whether a project fits the media and the model it is used with, and where its stored
// paths point. One policy for every tool (the GUI, `candide track --project`,
// `candide export`), stated in the README:
//  - a different frame count, or media whose content hash differs from the one the project
//    recorded, means the project is for other media: refused, in one sentence;
//  - a model file whose SHA-256 differs from the recorded one is refused the same way;
//  - a path stored in the project may be relative to the project file, so the two can move
//    together; when the project's model file exists it is the one used, unless the person
//    names another.
#include <string>

#include "candide/io/project_file.h"

namespace candide {

// `stored` as it is when empty, absolute or existing; else relative to the project's folder.
std::string path_beside_project(const std::string& project_path, const std::string& stored);

// The model a project is opened with: `requested` when given; else the project's own model
// file (resolved beside the project) when it exists; else `fallback`.
std::string project_model_path(const std::string& project_path, const Project& project, const std::string& requested,
                               const std::string& fallback);

// InputError naming the project and the model when the model file is not the one the
// project was made with (no recorded SHA-256: accepted).
void check_project_model(const Project& project, const std::string& project_path, const std::string& model_path);

// InputError naming the project and the media when the media has another frame count or
// another content hash than the project recorded (no recorded hash: accepted; a frame count
// of −1, media whose length is unknown: only the hash is compared).
// `media_hash` is media_content_hash(media_path), passed in so a caller that needs it anyway
// hashes once.
void check_project_media(const Project& project, const std::string& project_path, const std::string& media_path,
                         int frame_count, const std::string& media_hash);

}  // namespace candide
