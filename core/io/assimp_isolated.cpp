#include "io/assimp_isolated.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "io/input_error.h"

namespace catlas {
namespace {

// ---- the child: assimp, then the result as bytes ------------------------------------------------

// Every face of the file as read, before assimp's post-processing touches it: at least one index, each
// naming a vertex of its mesh (assimp 5.2's post-processing crashes with SIGBUS on a face of none).
void checkRawFaces(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    if (!mesh || (mesh->mNumFaces > 0 && !mesh->mFaces)) throw std::runtime_error("mesh " + std::to_string(m) + " is empty or corrupt");
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices) throw std::runtime_error("face " + std::to_string(f) + " has no vertex indices");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw std::runtime_error("face " + std::to_string(f) + " names vertex " + std::to_string(face.mIndices[k]) + " of " +
                                   std::to_string(mesh->mNumVertices));
    }
  }
}

AssimpTriangles readInThisProcess(const std::string& path, std::size_t maxTriangles) {
  Assimp::Importer importer;
  // Only triangles are wanted: points and lines are dropped, polygons triangulated, the node hierarchy
  // (glTF, OBJ groups) flattened into world coordinates; ValidateDataStructure checks every index.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene) checkRawFaces(*scene);
  if (scene)
    scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                         aiProcess_PreTransformVertices);
  if (!scene) throw std::runtime_error(importer.GetErrorString());
  AssimpTriangles out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto base = uint32_t(out.vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i)
      out.vertices.push_back({mesh->mVertices[i].x, mesh->mVertices[i].y, mesh->mVertices[i].z});
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw std::runtime_error("face " + std::to_string(f) + " uses vertex " + std::to_string(face.mIndices[k]) +
                                   ", but the mesh has only " + std::to_string(mesh->mNumVertices));
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
      if (out.triangles.size() > maxTriangles) return out;  // the caller refuses it by size
    }
  }
  return out;
}

bool writeAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w, n -= std::size_t(w);
  }
  return true;
}

// 'O', vertex count, triangle count, the arrays; or 'E', length, message.
[[noreturn]] void childMain(int fd, const std::string& path, std::size_t maxTriangles) {
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGILL, SIGFPE}) signal(sig, SIG_DFL);  // die, do not report
  std::string error;
  try {
    const AssimpTriangles t = readInThisProcess(path, maxTriangles);
    const uint64_t counts[2] = {t.vertices.size(), t.triangles.size()};
    const bool ok = writeAll(fd, "O", 1) && writeAll(fd, counts, sizeof counts) &&
                    writeAll(fd, t.vertices.data(), t.vertices.size() * sizeof t.vertices[0]) &&
                    writeAll(fd, t.triangles.data(), t.triangles.size() * sizeof t.triangles[0]);
    _exit(ok ? 0 : 3);
  } catch (const std::exception& e) {  // assimp's exceptions and AssimpAssertion (assimp_assert.h)
    error = e.what();
  } catch (...) {
    error = "an unknown error inside assimp";
  }
  const uint64_t length = error.size();
  const bool ok = writeAll(fd, "E", 1) && writeAll(fd, &length, sizeof length) && writeAll(fd, error.data(), error.size());
  _exit(ok ? 0 : 3);
}

// ---- the parent: collect, wait, judge ----------------------------------------------------------

// Reads until the child closes the pipe or the deadline passes (false).
bool readUntilClosed(int fd, std::string& bytes, std::chrono::steady_clock::time_point deadline, std::size_t limit) {
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, int(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t r = ::read(fd, buffer, sizeof buffer);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return true;  // closed (or broken): the exit status says which
    bytes.append(buffer, std::size_t(r));
    if (bytes.size() > limit) return true;  // the decoder refuses it
  }
}

AssimpTriangles decode(const std::string& bytes, const InputLocation& where) {
  const auto bad = [&] { return InputError(where, "cannot read the mesh: the reader's reply is incomplete"); };
  if (bytes.empty()) throw bad();
  std::size_t at = 1;
  const auto take = [&](void* out, std::size_t n) {
    if (n == 0) return;  // an empty array's data() may be null, which memcpy must not see
    if (bytes.size() - at < n) throw bad();
    std::memcpy(out, bytes.data() + at, n);
    at += n;
  };
  if (bytes[0] == 'E') {
    uint64_t length = 0;
    take(&length, sizeof length);
    if (length > bytes.size() - at) throw bad();
    throw InputError(where, "cannot read the mesh: " + bytes.substr(at, length));
  }
  if (bytes[0] != 'O') throw bad();
  uint64_t counts[2] = {0, 0};
  take(counts, sizeof counts);
  AssimpTriangles t;
  if (counts[0] > bytes.size() || counts[1] > bytes.size()) throw bad();
  t.vertices.resize(counts[0]);
  t.triangles.resize(counts[1]);
  take(t.vertices.data(), t.vertices.size() * sizeof t.vertices[0]);
  take(t.triangles.data(), t.triangles.size() * sizeof t.triangles[0]);
  return t;
}

std::string describeSignal(int sig) {
  const char* name = strsignal(sig);
  return std::to_string(sig) + (name ? std::string(", ") + name : std::string());
}

}  // namespace

AssimpTriangles readTrianglesWithAssimp(const std::string& path, std::size_t maxTriangles, std::chrono::milliseconds timeout) {
  const InputLocation where{path, 0, "", ""};
  int fds[2];
  if (::pipe(fds) != 0) throw InputError(where, std::string("cannot read the mesh: no pipe: ") + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]), ::close(fds[1]);
    throw InputError(where, std::string("cannot read the mesh: cannot start the reader: ") + std::strerror(errno));
  }
  if (child == 0) {
    ::close(fds[0]);
    childMain(fds[1], path, maxTriangles);
  }
  ::close(fds[1]);
  std::string bytes;
  // A bound on the reply: the triangle limit's triangles with three fresh vertices each.
  const std::size_t limit = 64 + (maxTriangles + 1) * (3 * sizeof(std::array<float, 3>) + sizeof(std::array<uint32_t, 3>));
  const bool finished = readUntilClosed(fds[0], bytes, std::chrono::steady_clock::now() + timeout, limit);
  ::close(fds[0]);
  if (!finished) ::kill(child, SIGKILL);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished)
    throw InputError(where, "cannot read the mesh: assimp did not finish reading it within " +
                                std::to_string(timeout.count() / 1000) + " s (a malformed file)");
  if (WIFSIGNALED(status))
    throw InputError(where, "cannot read the mesh: assimp crashed reading it (signal " + describeSignal(WTERMSIG(status)) +
                                "): the file is malformed");
  if (bytes.size() > limit) throw InputError(where, "cannot read the mesh: more triangles than the limit");
  return decode(bytes, where);
}

}  // namespace catlas
