#include "project_settings.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "contact/pose.h"

namespace catlas::ui {
namespace {

constexpr int kVersion = 1;

QJsonArray poseArray(const Pose& p) {
  QJsonArray a;
  for (double x : poseToVector(p)) a.append(x);  // Qt writes doubles shortest-round-trip: exact on reading
  return a;
}

QJsonObject faceMap(const std::map<std::string, double>& m) {
  QJsonObject o;
  for (const auto& [face, v] : m) o.insert(QString::fromStdString(face), v);
  return o;
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

bool readFaceMap(const QJsonValue& v, const Object& a, const Object& b, std::map<std::string, double>& out,
                 QString* why) {
  if (v.isUndefined()) return true;
  if (!v.isObject()) {
    *why = QStringLiteral("per-face steps must be an object {face: step}");
    return false;
  }
  out.clear();
  const QJsonObject o = v.toObject();
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string face = it.key().toStdString();
    const bool known = std::any_of(a.faces.begin(), a.faces.end(), [&](const Face& f) { return f.name == face; }) ||
                       std::any_of(b.faces.begin(), b.faces.end(), [&](const Face& f) { return f.name == face; });
    if (!known || !positive(it.value().toDouble(-1))) {
      *why = QStringLiteral("per-face step '%1': %2").arg(it.key(), known ? QStringLiteral("not a positive number")
                                                                            : QStringLiteral("no such face in the scene"));
      return false;
    }
    out[face] = it.value().toDouble();
  }
  return true;
}

}  // namespace

QByteArray projectSettingsToJson(const std::vector<SeedEntry>& seeds, const GenerationParameters& p, const Object& a,
                                 const Object& b) {
  QJsonArray seedArray;
  for (const SeedEntry& e : seeds) {
    QJsonObject s{{QStringLiteral("cf"), QString::fromStdString(e.seed.cf.text(a, b))}};
    // The realised pose reproduces the seed without a search; an unrealised seed keeps its start.
    if (e.realised.ok) s.insert(QStringLiteral("pose"), poseArray(e.realised.pose));
    else if (e.seed.pose) s.insert(QStringLiteral("pose"), poseArray(*e.seed.pose));
    if (e.seed.sampled) s.insert(QStringLiteral("sampled"), true);  // kept at that pose when reopened
    seedArray.append(s);
  }
  const QJsonObject generation{{QStringLiteral("angularStep"), p.angularStep},
                               {QStringLiteral("parametricStep"), p.parametricStep},
                               {QStringLiteral("faceAngular"), faceMap(p.faceAngular)},
                               {QStringLiteral("faceParametric"), faceMap(p.faceParametric)},
                               {QStringLiteral("M"), p.M},
                               {QStringLiteral("N"), p.N},
                               {QStringLiteral("multiChangeMotions"), p.multiChangeMotions},
                               {QStringLiteral("metContacts"), p.metContacts},
                               {QStringLiteral("joinBudget"), p.joinBudget}};
  const QJsonObject root{{QStringLiteral("version"), kVersion},
                         {QStringLiteral("seeds"), seedArray},
                         {QStringLiteral("generation"), generation}};
  return QJsonDocument(root).toJson();
}

bool projectSettingsFromJson(const QByteArray& json, const QString& file, const Object& a, const Object& b,
                             const GenerationParameters& defaults, ProjectSettings& out, QString* error) {
  QJsonParseError parse;
  const QJsonDocument d = QJsonDocument::fromJson(json, &parse);
  auto fail = [&](const QString& why) {
    *error = QStringLiteral("%1: %2").arg(file, why);
    return false;
  };
  if (parse.error != QJsonParseError::NoError) return fail(parse.errorString());
  const QJsonObject root = d.object();
  if (root.value(QStringLiteral("version")).toInt() != kVersion) return fail(QStringLiteral("unknown settings version"));
  out = {};
  const QJsonArray seedArray = root.value(QStringLiteral("seeds")).toArray();
  for (int i = 0; i < seedArray.size(); ++i) {
    const QJsonObject s = seedArray[i].toObject();
    SeedState seed;
    try {
      seed.cf = parseContactFormation(s.value(QStringLiteral("cf")).toString().toStdString(), a, b);
    } catch (const std::exception& e) {
      return fail(QStringLiteral("seed %1: %2").arg(i + 1).arg(QString::fromStdString(e.what())));
    }
    if (s.contains(QStringLiteral("pose"))) {
      const QJsonArray a = s.value(QStringLiteral("pose")).toArray();
      std::array<double, 6> v{};
      for (int k = 0; k < 6; ++k) {
        v[size_t(k)] = a.at(k).toDouble(NAN);
        if (a.size() != 6 || !std::isfinite(v[size_t(k)]))
          return fail(QStringLiteral("seed %1: a pose is six numbers tx ty tz rx ry rz").arg(i + 1));
      }
      seed.pose = poseFromVector(v);
    }
    seed.sampled = seed.pose && s.value(QStringLiteral("sampled")).toBool(false);
    out.seeds.push_back(std::move(seed));
  }
  GenerationParameters& p = out.parameters;
  p = defaults;
  const QJsonObject g = root.value(QStringLiteral("generation")).toObject();
  p.angularStep = g.value(QStringLiteral("angularStep")).toDouble(defaults.angularStep);
  p.parametricStep = g.value(QStringLiteral("parametricStep")).toDouble(defaults.parametricStep);
  p.M = g.value(QStringLiteral("M")).toInt(defaults.M);
  p.N = g.value(QStringLiteral("N")).toInt(defaults.N);
  p.multiChangeMotions = g.value(QStringLiteral("multiChangeMotions")).toBool(defaults.multiChangeMotions);
  p.metContacts = g.value(QStringLiteral("metContacts")).toBool(defaults.metContacts);
  p.joinBudget = g.value(QStringLiteral("joinBudget")).toInt(defaults.joinBudget);
  if (!positive(p.angularStep) || !positive(p.parametricStep) || p.M < 1 || p.N < 1)
    return fail(QStringLiteral("generation steps must be positive numbers and M, N positive integers"));
  if (p.joinBudget < 0) return fail(QStringLiteral("joinBudget is a number of analyse() calls, 0 or more"));
  QString why;
  if (!readFaceMap(g.value(QStringLiteral("faceAngular")), a, b, p.faceAngular, &why) ||
      !readFaceMap(g.value(QStringLiteral("faceParametric")), a, b, p.faceParametric, &why))
    return fail(why);
  return true;
}

}  // namespace catlas::ui
