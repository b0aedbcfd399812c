// The results section of the protocol (7.8.2.1 m, 7.8.3.1 c): sigma with its CI, bias with its
// uncertainty, the linearity table, the amplitude spectra, the error PSD, diagnostics, and the
// statement of conformity by the decision rule.
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "dsp/fft.h"
#include "dsp/resample.h"
#include "dsp/transfer.h"
#include "program/imo_profile.h"
#include "program/linearity.h"
#include "report/protocol_content.h"
#include "report/protocol_imo.h"
#include "session/session_verdict.h"

namespace rb::report {
namespace {

QString deg(double v, int decimals = 4) {
  return QString::number(v, 'f', decimals) + QString::fromUtf8("\u00b0");
}

std::vector<double> numbers(const QJsonArray& a) {
  std::vector<double> out;
  for (const auto& v : a) out.push_back(v.toDouble());
  return out;
}

// An expanded uncertainty k u of a stored standard uncertainty, a dash where none is stored.
QString expandedOrDash(const QJsonObject& p, const char* key, int decimals) {
  if (!p.contains(key) || !(p["u_dof"].toDouble() > 0.0)) return QString::fromUtf8("\u2014");
  return QString::number(program::kLinearityCoverageFactor * p[key].toDouble(), 'f', decimals);
}

QString pointDecision(const QJsonObject& p, const ProtocolTexts& t) {
  const QString d = p["decision"].toString(p["pass"].toBool() ? "pass" : "fail");
  return d == "pass" ? t.yes : d == "fail" ? t.no : t.noStatement;
}

Block linearityTable(const QJsonObject& lin, const ProtocolTexts& t) {
  Block b{Block::Kind::Table, {}, {}, {t.linearityHeaders.split('|'), {}}, {}};
  for (const auto& v : lin["points"].toArray()) {
    const QJsonObject p = v.toObject();
    b.table.rows.push_back(
        {QString::number(p["period_s"].toDouble(), 'g', 4),
         QString::number(p["amplitude_deg"].toDouble(), 'g', 4),
         QString::number(p["gain"].toDouble(), 'f', 4), expandedOrDash(p, "u_gain", 4),
         QString::number(p["phase_deg"].toDouble(), 'f', 2), expandedOrDash(p, "u_phase_deg", 2),
         QString::number(p["residual_deg"].toDouble(), 'f', 4),
         QString::number(p["thd"].toDouble(), 'f', 4), p["pass"].toBool() ? t.yes : t.no,
         pointDecision(p, t)});
  }
  return b;
}

// The amplitude spectrum of the stand's reference angle over the run: 2 |X_k| / N.
PlotSeries reproducedSpectrum(const session::SessionReader& s, const session::RunInfo& run,
                              const QString& name) {
  PlotSeries out{name, {}, {}, false};
  const auto ref = s.streamByRole(session::StreamRole::Reference);
  if (!ref) return out;
  const auto record =
      s.readStream(ref->id, {run.start_s, std::isfinite(run.end_s) ? run.end_s : INFINITY});
  if (record.size() < 16) return out;
  const double rate = dsp::medianRate(record);
  const auto n =
      static_cast<std::size_t>((record.time_s.back() - record.time_s.front()) * rate) + 1;
  auto x = dsp::interpolateLinear(record, record.time_s.front(), rate, n);
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  for (double& v : x) v -= mean;
  dsp::RealFft fft(x.size());
  std::vector<dsp::Complex> spectrum;
  fft.forward(x, spectrum);
  for (std::size_t k = 1; k < spectrum.size(); ++k) {
    out.x.push_back(k * rate / x.size());
    out.y.push_back(2.0 * std::abs(spectrum[k]) / x.size());
  }
  return out;
}

PlotSeries targetSpectrum(const QJsonObject& program, const QString& name) {
  PlotSeries out{name, {}, {}, true};
  for (const auto& v : program["harmonics"].toArray()) {
    out.x.push_back(v.toObject()["frequency_hz"].toDouble());
    out.y.push_back(v.toObject()["amplitude_deg"].toDouble());
  }
  return out;
}

Block amplitudePlot(const session::SessionReader& s, const session::RunInfo& run,
                    const ProtocolTexts& t, std::optional<dsp::Band> band,
                    QStringList& deviations) {
  PlotSpec p{t.amplitudeTitle, t.frequency, t.amplitudeUnit, false, {}, band};
  PlotSeries target = targetSpectrum(run.program, t.target);
  if (target.x.empty()) deviations << t.noProgram;
  const double maxTarget =
      target.x.empty() ? 0.5 : *std::max_element(target.x.begin(), target.x.end());
  PlotSeries reproduced = reproducedSpectrum(s, run, t.reproduced);
  std::size_t keep = 0;  // up to twice the highest program frequency
  while (keep < reproduced.x.size() && reproduced.x[keep] <= std::max(2 * maxTarget, 0.5)) ++keep;
  reproduced.x.resize(keep), reproduced.y.resize(keep);
  p.series = {reproduced, target};
  return {Block::Kind::Plot, {}, {}, {}, p};
}

Block psdPlot(const QJsonObject& r, const ProtocolTexts& t, std::optional<dsp::Band> band) {
  const QJsonObject psd = r["psd"].toObject();
  PlotSpec p{t.psdTitle,
             t.frequency,
             t.psdUnit,
             true,
             {{"G(f)", numbers(psd["frequency_hz"].toArray()),
               numbers(psd["density_deg2_per_hz"].toArray()), false}},
             band,
             true};  // log frequency: the roll band is a decade or two below Nyquist
  return {Block::Kind::Plot, {}, {}, {}, p};
}

// The sensor as a linear system, from the stored transfer estimate: gain and phase on the bins
// of the coherent band (coherence at least kCoherent; elsewhere they are noise), coherence up to
// twice the band's top. Empty (no blocks) for results stored without a transfer estimate.
std::vector<Block> transferPlots(const QJsonObject& r, const ProtocolTexts& t,
                                 std::optional<dsp::Band> band) {
  constexpr double kCoherent = 0.5;
  const QJsonObject tf = r["transfer"].toObject();
  const auto f = numbers(tf["frequency_hz"].toArray()), gain = numbers(tf["gain"].toArray()),
             phase = numbers(tf["phase_rad"].toArray()),
             coherence = numbers(tf["coherence"].toArray());
  const auto shown = dsp::coherentResponse({f, gain, phase, coherence}, kCoherent);
  if (!(shown.top_hz > 0)) return {};
  PlotSeries g{t.gainName, shown.frequency_hz, shown.gain, false},
      c{t.coherenceName, shown.coherenceFrequency_hz, shown.coherence, false},
      p{t.phaseName, shown.frequency_hz, shown.phase_deg, false};
  PlotSpec response{t.transferTitle, t.frequency, t.transferUnit, false, {g, c}, band, true};
  PlotSpec phasePlot{t.phaseTitle, t.frequency, t.phaseUnit, false, {p}, band, true};
  return {{Block::Kind::Plot, {}, {}, {}, response}, {Block::Kind::Plot, {}, {}, {}, phasePlot}};
}

// The offset at rest, the dynamic bias and the total error, each with U at k = 2 (results stored
// before they existed have none of these keys).
void addDynamicBias(std::vector<std::pair<QString, QString>>& f, const QJsonObject& r,
                    const ProtocolTexts& t) {
  if (!r.contains("total_error_deg")) return;
  const QString u = QStringLiteral("%1; %2 = %3");
  if (r.contains("static_offset")) {
    const QJsonObject o = r["static_offset"].toObject();
    f.push_back({t.staticOffset, t.staticOffsetValue.arg(deg(o["offset_deg"].toDouble()))
                                     .arg(o["rest_s"].toDouble(), 0, 'f', 1)
                                     .arg(deg(2.0 * o["uncertainty_deg"].toDouble()))});
    f.push_back({t.dynamicBias, u.arg(deg(r["dynamic_bias_deg"].toDouble()), t.biasUncertainty,
                                      deg(2.0 * r["dynamic_bias_uncertainty_deg"].toDouble()))});
  }
  f.push_back({t.totalError, u.arg(deg(r["total_error_deg"].toDouble()), t.biasUncertainty,
                                   deg(2.0 * r["total_error_uncertainty_deg"].toDouble()))});
}

std::vector<std::pair<QString, QString>> resultFields(const QJsonObject& r,
                                                      const session::SessionMetadata& m,
                                                      const ProtocolTexts& t) {
  const QJsonArray ci = r["error_rms_ci95_deg"].toArray();
  const double sigma = r["error_rms_deg"].toDouble(), nu = r["degrees_of_freedom"].toDouble();
  const double u = m.stand.encoderUncertainty_deg;
  // A mean's uncertainty, sqrt(G_r(0) / 2T) (older results: from the variance's dof).
  const double uMean = r.contains("bias_uncertainty_deg")
                           ? r["bias_uncertainty_deg"].toDouble()
                           : sigma / std::sqrt(std::max(1.0, nu / 2.0));
  const double biasU = 2.0 * std::sqrt(u * u + uMean * uMean);
  const QJsonObject unc = r["uncertainty"].toObject();
  std::vector<std::pair<QString, QString>> f{
      {t.sigma, deg(sigma)},
      {t.ci, QStringLiteral("[%1, %2]").arg(deg(ci[0].toDouble()), deg(ci[1].toDouble()))},
      {t.dof, QString::number(nu, 'f', 0)},
      {t.expanded, unc.isEmpty() ? t.none
                                 : t.expandedValue.arg(deg(unc["expanded_deg"].toDouble()))
                                       .arg(unc["coverage_factor"].toDouble(), 0, 'f', 2)
                                       .arg(unc["effective_dof"].toDouble(), 0, 'f', 0)
                                       .arg(deg(unc["combined_deg"].toDouble(), 5))},
      {t.bias, QStringLiteral("%1; %2 = %3")
                   .arg(deg(r["bias_deg"].toDouble()), t.biasUncertainty, deg(biasU))}};
  addDynamicBias(f, r, t);
  if (r.contains("band_rms_deg")) {
    const QJsonArray b = r["band_hz"].toArray();
    f.push_back({t.bandRms, t.bandValue.arg(deg(r["band_rms_deg"].toDouble()))
                                .arg(b[0].toDouble())
                                .arg(b[1].toDouble())});
  }
  f.push_back({t.record, t.recordValue.arg(r["samples"].toInteger())
                             .arg(r["sample_rate_hz"].toDouble(), 0, 'g', 6)
                             .arg(r["duration_s"].toDouble(), 0, 'f', 1)});
  f.push_back({t.lag, t.lagValue.arg(r["max_lag_s"].toDouble(), 0, 'g', 4)
                          .arg(r["max_lag_samples"].toInteger())
                          .arg(r["window"].toString())});
  f.push_back({t.latency, t.secondsValue.arg(r["latency_s"].toDouble(), 0, 'f', 4)});
  f.push_back({t.motionShare, QStringLiteral("%1 %").arg(
                                  100 * r["motion_correlated_share"].toDouble(), 0, 'f', 1)});
  f.push_back({t.checks, QStringLiteral("%1, %2").arg(deg(r["sample_rms_deg"].toDouble()),
                                                      deg(r["welch_rms_deg"].toDouble()))});
  return f;
}

Block diagnosticsFields(const QJsonObject& r, const ProtocolTexts& t) {
  const QJsonObject d = r["diagnostics"].toObject();
  QStringList flags, peaks;
  // The engine's flags (stored in English) in the protocol's language.
  for (const auto& f : d["flags"].toArray()) {
    const QString flag = f.toString();
    flags << (flag == QLatin1String("low-frequency drift")    ? t.flagDrift
              : flag == QLatin1String("high-frequency noise") ? t.flagNoise
                                                              : flag);
  }
  for (const auto& p : d["peaks"].toArray())
    peaks << t.peakValue.arg(p.toObject()["frequency_hz"].toDouble(), 0, 'f', 4)
                 .arg(100 * p.toObject()["share"].toDouble(), 0, 'f', 1);
  return fields(
      {{t.drift, QStringLiteral("%1 %").arg(100 * d["drift_share"].toDouble(), 0, 'f', 1)},
       {t.hfNoise, QStringLiteral("%1 %").arg(100 * d["hf_noise_share"].toDouble(), 0, 'f', 1)},
       {t.flags, flags.isEmpty() ? t.none : flags.join(", ")},
       {t.peaks, peaks.isEmpty() ? t.none : peaks.join(", ")}});
}

// sigma's sentence: the decision rule on sigma with U, k and T.
QString sigmaText(const session::VerdictInputs& in, const session::Verdict& v,
                  dsp::Decision decision, const ProtocolTexts& t) {
  const QString* rule = decision == dsp::Decision::Pass   ? &t.conforms
                        : decision == dsp::Decision::Fail ? &t.notConforms
                                                          : &t.inconclusive;
  return rule->arg(QString::number(*in.sigma_deg, 'f', 4), QString::number(v.expanded_deg, 'f', 4),
                   QString::number(v.coverageFactor, 'f', 2),
                   QString::number(*in.tolerance_deg, 'g', 6));
}

// A type-test profile's verdict: the criteria that decided it, then sigma where T is set.
QString profileText(const session::VerdictInputs& in, const session::Verdict& v,
                    const ProtocolTexts& t) {
  const auto& p = *in.profile;
  if (!p.error.isEmpty()) return t.imoFailed.arg(p.error);
  QStringList failed, open;
  for (const auto& c : p.criteria) {
    if (c.decision == dsp::Decision::Fail) failed << imoCriterionTitle(c.name, t);
    if (c.decision == dsp::Decision::NoStatement) open << imoCriterionTitle(c.name, t);
  }
  QString text = !failed.isEmpty() ? t.imoNotConforms.arg(p.name, failed.join(", "))
                 : !open.isEmpty() ? t.imoInconclusive.arg(p.name, open.join(", "))
                                   : t.imoConforms.arg(p.name);
  if (in.sigma_deg && in.tolerance_deg && in.runCompleted)
    text +=
        ' ' +
        sigmaText(in, v, dsp::decide(*in.sigma_deg, v.expanded_deg, *in.tolerance_deg, in.rule), t);
  return text;
}

// The session's one verdict (session_verdict.h), stated with U, k and T.
void decide(const session::SessionReader& s, const ProtocolTexts& t, QString& conformity,
            QString& text) {
  const session::VerdictInputs in = session::verdictInputs(s);
  const session::Verdict v = session::decideVerdict(in);
  conformity = v.conformity;
  if (!in.integrityOk) {
    text = t.integrity.arg(s.openReport().issues.empty() ? QString()
                                                         : s.openReport().issues.front().what);
  } else if (in.profile) {
    text = profileText(in, v, t);
  } else if (conformity == "no statement") {
    text = !in.sigma_deg ? t.noDynamic : !in.runCompleted ? t.runIncomplete : t.noTolerance;
  } else if (in.linearityPass && !*in.linearityPass) {
    text = t.linearityFailed;
  } else {
    text = sigmaText(in, v, v.decision, t);
  }
}

}  // namespace

Section buildResults(const session::SessionReader& s, const ProtocolTexts& t,
                     QStringList& deviations, QString& conformity, QString& conformityText) {
  Section sec{t.secResults + "  (7.8.2.1 m; 7.8.3.1 c)", {}};
  const auto m = s.metadata();
  if (!s.openReport().ok()) deviations << t.integrity.arg(s.openReport().issues.front().what);
  if (const auto lin = s.latestAnalysisOfKind(QStringLiteral("linearity"))) {
    sec.blocks.push_back(emphasis(t.linearity));
    sec.blocks.push_back(linearityTable(lin->result, t));
    sec.blocks.push_back(paragraph(t.linearityNote));
    const bool linearityFailed = !lin->result["pass"].toBool();
    sec.blocks.push_back(
        paragraph(t.linearitySummary.arg(lin->result["gain_mean"].toDouble(), 0, 'f', 4)
                      .arg(lin->result["gain_std"].toDouble(), 0, 'f', 4)
                      .arg(lin->result["tolerance"].toDouble())
                      .arg(linearityFailed ? t.no : t.yes)));
  } else if (m.profile != QLatin1String(program::kImoProfileName)) {  // none in that profile
    deviations << t.noLinearity;
  }
  const auto run = s.lastRun(session::RunKind::Dynamic);
  const auto a = run ? s.latestAnalysis(run->id, QStringLiteral("dynamic")) : std::nullopt;
  addRestNoise(s, t, sec, a ? &a->result : nullptr);
  if (!a) {
    deviations << t.noDynamic;
    decide(s, t, conformity, conformityText);
    return sec;
  }
  if (run->status != session::RunStatus::Completed)
    deviations << t.runStatus.arg(session::statusName(run->status), run->statusDetail);
  if (a->revision > 1) deviations << t.revision.arg(a->revision).arg(a->reason);
  const auto band = m.device.workingBand;
  sec.blocks.push_back(emphasis(t.results));
  sec.blocks.push_back(fields(resultFields(a->result, m, t)));
  sec.blocks.push_back(amplitudePlot(s, *run, t, band, deviations));
  sec.blocks.push_back(psdPlot(a->result, t, band));
  for (Block& plot : transferPlots(a->result, t, band)) sec.blocks.push_back(std::move(plot));
  sec.blocks.push_back(emphasis(t.diagnostics));
  sec.blocks.push_back(diagnosticsFields(a->result, t));
  decide(s, t, conformity, conformityText);
  return sec;
}

}  // namespace rb::report
