#pragma once

#include <string>
#include <string_view>

namespace rcdpr::systems {

// The one way this project writes a file that someone may be reading, or that must survive a crash
// (checkpoints, policies, CSV files, figures; a sweep job's train.log, a log a process appends to
// as it runs, is the one file written otherwise): the contents go to a temporary file beside `path`
// ("<path>.tmp.<process id>", so two processes never share one), which is flushed to disk (fsync),
// closed and renamed over `path`; then the directory is flushed so that the rename itself lasts.
// A reader sees the old file or the new one, never a part of either; a failed write leaves the old
// file as it was and removes the temporary. Errors are std::runtime_error, "<caller>: <what> '<file>'
// failed (<reason>)" or "<caller>: cannot open '<temporary>' for writing (<reason>)".
void WriteFileAtomically(const std::string& path, std::string_view contents,
                         const std::string& caller = "WriteFileAtomically");

// The temporary path WriteFileAtomically uses for `path` in this process.
std::string TemporaryPathFor(const std::string& path);

// Moves a finished file that another program wrote (e.g. gnuplot's figure) over `path`, flushing
// it and the directory as WriteFileAtomically does; removes `temporary_path` when that fails.
void ReplaceAtomically(const std::string& temporary_path, const std::string& path,
                       const std::string& caller = "ReplaceAtomically");

}  // namespace rcdpr::systems
