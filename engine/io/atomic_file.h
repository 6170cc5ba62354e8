#pragma once
// The one way the project touches whole files. Writes are atomic so that readers only ever
// see the old contents or the new ones: a profile or recording that a crash cut in half
// would be refused later, or worse, half-trusted.
#include <filesystem>
#include <string>

namespace fa {

// Writes `contents` to a new file beside `target` (same directory, so the rename cannot
// cross file systems), fsyncs it, and renames it over `target`. On any failure the temporary
// file is removed, `target` is left as it was, and InputError names the path and the reason:
// "cannot write 'out/x.csv': No such file or directory".
void writeFileAtomically(const std::filesystem::path& target, const std::string& contents);

// Throws the InputError writeFileAtomically would give where `target`'s folder is missing or
// not writable ("cannot write 'out/x.glb': No such file or directory"), writing nothing: for a
// verb to say so before a long computation rather than after it.
void checkWritableFolder(const std::filesystem::path& target);

// The whole file as bytes; InputError "cannot read 'p.json': No such file or directory".
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace fa
