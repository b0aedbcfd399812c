#include "report/protocol_texts.h"

#include <QCoreApplication>
#include <QTranslator>

#include "report/protocol.h"

namespace rb::report {

// The protocol's fixed texts are RollBench translations like any other (resources/translations,
// context rb::report::ProtocolTextSource), translated through a translator of their own: a
// protocol's language is chosen per protocol (ProtocolOptions::language), independently of the
// interface language, which stays untouched.
class ProtocolTextSource {
  Q_DECLARE_TR_FUNCTIONS(rb::report::ProtocolTextSource)

 public:
  explicit ProtocolTextSource(Language language) {
    if (language == Language::Russian)
      loaded_ = translator_.load(QStringLiteral(":/i18n/rollbench_ru.qm"));
  }
  bool loaded() const { return loaded_; }
  ProtocolTexts texts() const;

 private:
  QString tx(const char* source) const {
    const QString translated =
        loaded_ ? translator_.translate("rb::report::ProtocolTextSource", source) : QString();
    return translated.isEmpty() ? QString::fromUtf8(source) : translated;
  }
  QTranslator translator_;
  bool loaded_ = false;
};

ProtocolTexts ProtocolTextSource::texts() const {
  ProtocolTexts t;
  t.title =
      tx(QT_TR_NOOP("Test report: dynamic error of a navigation sensor under ship roll motion"));
  t.protocolNo = tx(QT_TR_NOOP("Protocol"));
  t.pageOf = tx(QT_TR_NOOP("Page %1 of %2"));
  t.endOfReport = tx(QT_TR_NOOP("End of report"));
  t.amendment = tx(QT_TR_NOOP("Amended protocol: it replaces protocol %1. Reason: %2"));
  t.clause = tx(QT_TR_NOOP("ISO/IEC 17025:2017 7.8.2.1"));
  t.secLab = tx(QT_TR_NOOP("1. Laboratory"));
  t.secCustomer = tx(QT_TR_NOOP("2. Customer"));
  t.secItem = tx(QT_TR_NOOP("3. Item tested"));
  t.secDates = tx(QT_TR_NOOP("4. Dates and sampling"));
  t.secMethod = tx(QT_TR_NOOP("5. Method and conditions"));
  t.secResults = tx(QT_TR_NOOP("6. Results"));
  t.secDeviations = tx(QT_TR_NOOP("7. Deviations from the method"));
  t.secConformity = tx(QT_TR_NOOP("8. Decision rule and statement of conformity"));
  t.secAuthorisation = tx(QT_TR_NOOP("9. Authorisation"));
  t.name = tx(QT_TR_NOOP("Name"));
  t.address = tx(QT_TR_NOOP("Address"));
  t.contact = tx(QT_TR_NOOP("Contact"));
  t.location = tx(QT_TR_NOOP("Location of the work"));
  t.notStated = tx(QT_TR_NOOP("not stated"));
  t.deviceType = tx(QT_TR_NOOP("Type"));
  t.model = tx(QT_TR_NOOP("Model"));
  t.manufacturer = tx(QT_TR_NOOP("Manufacturer"));
  t.serial = tx(QT_TR_NOOP("Serial number"));
  t.firmware = tx(QT_TR_NOOP("Firmware"));
  t.description = tx(QT_TR_NOOP("Description"));
  t.condition = tx(QT_TR_NOOP("Condition on receipt"));
  t.received = tx(QT_TR_NOOP("Date received"));
  t.tested = tx(QT_TR_NOOP("Date(s) tested"));
  t.issued = tx(QT_TR_NOOP("Date of issue"));
  t.sampling = tx(QT_TR_NOOP("Sampling"));
  t.samplingText = tx(QT_TR_NOOP(
      "Not applicable: the item was submitted by the customer; the laboratory did no sampling."));
  t.method = tx(QT_TR_NOOP("Method"));
  t.methodText = tx(QT_TR_NOOP(
      "Dynamic error by the correlation and spectral method of D. G. Gryazin and O. O. Belova, "
      "\"Experimental method for estimating the dynamic error of devices and sensors under their "
      "operating "
      "conditions\", Sci. Tech. J. Inf. Technol. Mech. Opt. 23(3), 2023, 652–658, "
      "doi:10.17586/2226-1494-2023-23-3-652-658."));
  t.software = tx(QT_TR_NOOP("Software"));
  t.parameters = tx(QT_TR_NOOP("Analysis parameters"));
  t.stand = tx(QT_TR_NOOP("Motion stand"));
  t.calibration = tx(QT_TR_NOOP("Stand calibration"));
  t.encoderUncertainty = tx(QT_TR_NOOP("Reference angle standard uncertainty"));
  t.environment = tx(QT_TR_NOOP("Environment"));
  t.profile = tx(QT_TR_NOOP("Test profile"));
  t.operatorName = tx(QT_TR_NOOP("Operator"));
  t.results = tx(QT_TR_NOOP("Dynamic error (stage 2)"));
  t.sigma = tx(QT_TR_NOOP("Dynamic error RMS σ"));
  t.ci = tx(QT_TR_NOOP("95 % confidence interval of σ"));
  t.dof = tx(QT_TR_NOOP("Equivalent degrees of freedom"));
  t.bias = tx(QT_TR_NOOP("Bias (static error, removed)"));
  t.biasUncertainty = tx(QT_TR_NOOP("expanded uncertainty U (k = 2)"));
  t.staticOffset = tx(QT_TR_NOOP("Offset at rest"));
  t.staticOffsetValue = tx(QT_TR_NOOP("%1 over %2 s of rest; U (k = 2) = %3"));
  t.dynamicBias = tx(QT_TR_NOOP("Dynamic bias b (in motion minus at rest)"));
  t.totalError = tx(QT_TR_NOOP("Total error √(b² + σ²)"));
  t.bandRms = tx(QT_TR_NOOP("RMS in the working band"));
  t.record = tx(QT_TR_NOOP("Record"));
  t.lag = tx(QT_TR_NOOP("Correlation interval M, lag window"));
  t.latency = tx(QT_TR_NOOP("Apparent latency"));
  t.motionShare = tx(QT_TR_NOOP("Share of the variance explained by the motion"));
  t.checks = tx(QT_TR_NOOP("Cross-checks (sample RMS, Welch RMS)"));
  t.drift = tx(QT_TR_NOOP("Low-frequency drift share"));
  t.hfNoise = tx(QT_TR_NOOP("High-frequency noise share"));
  t.flags = tx(QT_TR_NOOP("Flags"));
  t.peaks = tx(QT_TR_NOOP("Error peaks"));
  t.linearity = tx(QT_TR_NOOP("Linearity (stage 1): gain K(T, A)"));
  t.linearityHeaders =
      tx(QT_TR_NOOP("T, s|A, deg|K|U(K)|phase, deg|U(φ), deg|resid., deg|THD|pass|decision"));
  t.linearityNote = tx(QT_TR_NOOP(
      "U(K), U(φ): expanded uncertainties U = k u with k = 2 (about 95 %; JCGM 100:2008), "
      "from the least-squares covariance of the sine fits of reference and device and the "
      "residuals' spectra at the period; — where the stored point carries none. A point "
      "passes when |K − 1| does not exceed the tolerance; its decision by guarded acceptance "
      "(guard band w = U) is yes when |K − 1| + U does not exceed it, no when "
      "|K − 1| − U does, otherwise undecided (no statement possible)."));
  t.noStatement = tx(QT_TR_NOOP("undecided"));
  t.linearitySummary = tx(QT_TR_NOOP("Mean K = %1 ± %2 (tolerance ±%3): %4"));
  t.yes = tx(QT_TR_NOOP("yes"));
  t.no = tx(QT_TR_NOOP("no"));
  t.diagnostics = tx(QT_TR_NOOP("Diagnostics"));
  t.restHeading = tx(QT_TR_NOOP("Sensor noise at rest"));
  t.restRecordValue = tx(QT_TR_NOOP("%1 samples at %2 Hz (%3 s), the stand held still at 0°"));
  t.restWhite = tx(QT_TR_NOOP("White angle noise N"));
  t.restBias = tx(QT_TR_NOOP("Bias instability B"));
  t.restBiasValue = tx(QT_TR_NOOP("%1 (lowest deviation at τ = %2 s)"));
  t.restWalk = tx(QT_TR_NOOP("Random walk K"));
  t.restMinimum = tx(QT_TR_NOOP("Lowest Allan deviation"));
  t.restMinimumValue = tx(QT_TR_NOOP("%1° at τ = %2 s"));
  t.restBudget = tx(QT_TR_NOOP("Sensor drift in the budget of σ"));
  t.restBudgetValue = tx(QT_TR_NOOP("u = %1° (the Allan deviation at τ = T/2 = %2 s)"));
  t.restNotFitted = tx(QT_TR_NOOP("not supported by the data"));
  t.restPlotTitle = tx(QT_TR_NOOP("Overlapping Allan deviation of the angle at rest"));
  t.restTau = tx(QT_TR_NOOP("τ, s"));
  t.restSigma = tx(QT_TR_NOOP("σ(τ), deg"));
  t.restSeries = tx(QT_TR_NOOP("σ(τ)"));
  t.restMethod = tx(QT_TR_NOOP(
      "The angle recorded at rest is treated as frequency-like data; its overlapping Allan "
      "deviation over octave τ (NIST SP 1065, Riley 2008) is fitted with the model "
      "σ²(τ) = N²/τ + (2 ln 2/π) B² + K² τ/3 (IEEE Std 952-1997 annex C; IEEE Std 1554-2005). "
      "The analysis of σ removes the mean error of its record, so the sensor's wander within "
      "a record of length T enters the budget of σ as the Allan deviation at τ = T/2."));
  t.relateOnly = tx(QT_TR_NOOP("The results relate only to the item tested."));
  t.external = tx(QT_TR_NOOP("No results in this protocol come from external providers."));
  t.externalImported = tx(QT_TR_NOOP(
      "The records analysed were supplied as files and not recorded on this laboratory's stand: "
      "%1."));
  t.decisionRule = tx(QT_TR_NOOP(
      "Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, guarded acceptance with guard "
      "band w = U): "
      "the item conforms when σ + U does not exceed the specified tolerance T, U being the "
      "expanded "
      "uncertainty of σ (JCGM 100:2008) with coverage factor k for about 95 %; it does not "
      "conform when "
      "σ − U exceeds T; otherwise no statement of conformity is possible."));
  t.conforms =
      tx(QT_TR_NOOP("CONFORMS: σ = %1° with U = %2° (k = %3); σ + U does not exceed T = "
                    "%4°."));
  t.notConforms =
      tx(QT_TR_NOOP("DOES NOT CONFORM: σ = %1° exceeds T = %4° by more than U = %2° (k = "
                    "%3)."));
  t.inconclusive =
      tx(QT_TR_NOOP("NO STATEMENT OF CONFORMITY: T = %4° lies within σ ± U = %1° ± "
                    "%2° (k = %3)."));
  t.expanded = tx(QT_TR_NOOP("Expanded uncertainty of σ (JCGM 100:2008)"));
  t.expandedValue = tx(QT_TR_NOOP("U = %1, k = %2 (ν_eff = %3), u_c = %4"));
  t.runIncomplete =
      tx(QT_TR_NOOP("The dynamic run did not complete: no statement of conformity is made."));
  t.noTolerance =
      tx(QT_TR_NOOP("No tolerance is specified for the item: no statement of conformity is made."));
  t.linearityFailed =
      tx(QT_TR_NOOP("DOES NOT CONFORM: the linearity stage failed, so the channel is not linear."));
  t.noLinearity =
      tx(QT_TR_NOOP("No linearity stage (stage 1 of the method) is recorded in the session."));
  t.runStatus = tx(QT_TR_NOOP("The dynamic run ended as %1: %2."));
  t.noProgram = tx(QT_TR_NOOP(
      "No stand program with harmonics is recorded: the target spectrum cannot be shown."));
  t.revision = tx(QT_TR_NOOP(
      "The results are from analysis revision %1 (%2); the original revision is kept in the "
      "session."));
  t.integrity = tx(QT_TR_NOOP("The session file reports integrity issues: %1."));
  t.noDynamic = tx(QT_TR_NOOP("No dynamic-error result is recorded in the session."));
  t.none = tx(QT_TR_NOOP("None."));
  t.authorisedBy = tx(QT_TR_NOOP("Authorised by"));
  t.signedWith = tx(QT_TR_NOOP(
      "This protocol is signed electronically (embedded PDF signature, CMS, SHA-256) with the "
      "certificate: %1."));
  t.testCertificate = tx(QT_TR_NOOP(
      "WARNING: signed with a SELF-SIGNED TEST CERTIFICATE that no certification authority issued "
      "to the "
      "laboratory. The signature shows that the document is unchanged, not who issued it."));
  t.notSigned = tx(QT_TR_NOOP("This protocol is not signed electronically."));
  t.psdTitle = tx(QT_TR_NOOP("Error power spectral density G(f)"));
  t.frequency = tx(QT_TR_NOOP("Frequency, Hz"));
  t.psdUnit = tx(QT_TR_NOOP("G, deg²/Hz"));
  t.amplitudeTitle = tx(QT_TR_NOOP("Amplitude spectra: target (program) and reproduced (stand)"));
  t.amplitudeUnit = tx(QT_TR_NOOP("Amplitude, deg"));
  t.target = tx(QT_TR_NOOP("target"));
  t.reproduced = tx(QT_TR_NOOP("reproduced"));
  t.band = tx(QT_TR_NOOP("working band"));
  t.transferTitle = tx(QT_TR_NOOP(
      "Frequency response H(f) = G_xy / G_xx of the sensor: gain where coherent, and coherence"));
  t.transferUnit = tx(QT_TR_NOOP("|H|, γ²"));
  t.gainName = tx(QT_TR_NOOP("gain |H|"));
  t.coherenceName = tx(QT_TR_NOOP("coherence γ²"));
  t.phaseTitle = tx(QT_TR_NOOP("Phase of H(f) where coherent (a lag shows as a falling line)"));
  t.phaseUnit = tx(QT_TR_NOOP("Phase, deg"));
  t.phaseName = tx(QT_TR_NOOP("phase of H"));
  // The technical records section and the values with units.
  t.recHeading = tx(QT_TR_NOOP("10. Technical records"));
  t.recIntro =
      tx(QT_TR_NOOP("The results were computed from the session below. The SHA-256 content digest "
                    "covers every sample, the runs and their programs, the metadata and the "
                    "analyses up to the one named (docs/session-format.md)."));
  t.recSessionId = tx(QT_TR_NOOP("Session id"));
  t.recFile = tx(QT_TR_NOOP("Session file"));
  t.recDigest = tx(QT_TR_NOOP("Content digest (SHA-256)"));
  t.recThrough = tx(QT_TR_NOOP("Covers analyses"));
  t.recReported = tx(QT_TR_NOOP("Analyses reported"));
  t.recDynamic = tx(QT_TR_NOOP("dynamic"));
  t.recLinearity = tx(QT_TR_NOOP("linearity"));
  t.recNone = tx(QT_TR_NOOP("none"));
  t.recCheck = tx(QT_TR_NOOP("Check: rollbench-cli verify PROTOCOL.pdf --session FILE.rbsession"));
  t.recDescribe = tx(QT_TR_NOOP("%1: run %2, revision %3 (analysis %4)"));
  t.recordValue = tx(QT_TR_NOOP("%1 samples, %2 Hz, %3 s"));
  t.bandValue = tx(QT_TR_NOOP("%1 (%2–%3 Hz)"));
  t.lagValue = tx(QT_TR_NOOP("%1 s (%2), %3"));
  t.secondsValue = tx(QT_TR_NOOP("%1 s"));
  t.peakValue = tx(QT_TR_NOOP("%1 Hz (%2 %)"));
  t.flagDrift = tx(QT_TR_NOOP("low-frequency drift"));
  t.flagNoise = tx(QT_TR_NOOP("high-frequency noise"));
  t.imoHeading = tx(QT_TR_NOOP("6.%1 IMO MSC.363(92) criterion: %2"));
  t.imoIntro = tx(QT_TR_NOOP(
      "Type test of an electronic inclinometer to IMO resolution MSC.363(92) by the methods of "
      "ISO/PAS 19697 (profile imo-msc363): the instrument's HRM sentence (IEC 61162-1) is "
      "compared at each report with the reference computed by the same definitions from the "
      "stand's encoder over the same window, lined up in time (the instrument's delay: %1 s)."));
  t.imoLabSet = tx(QT_TR_NOOP(
      "The profile's parameters (heel steps, roll periods and amplitudes, durations, windows, "
      "limits) were set by the laboratory from its copy of the standard and are stored with the "
      "session; RollBench's defaults are documented in docs/imo-profile.md."));
  t.imoParameters = tx(QT_TR_NOOP("Profile parameters"));
  t.imoHeel = tx(QT_TR_NOOP("heel angle"));
  t.imoPeriod = tx(QT_TR_NOOP("roll period"));
  t.imoAmpPort = tx(QT_TR_NOOP("roll amplitude to port"));
  t.imoAmpStbd = tx(QT_TR_NOOP("roll amplitude to starboard"));
  t.imoClauseHeel = tx(QT_TR_NOOP(
      "MSC.363(92), annex, section 3 (definitions): the actual heel angle is the momentary angle "
      "of roll referenced to a levelled ship; read at the static heel steps after settling. The "
      "heel under roll is the paper's dynamic error below."));
  t.imoClausePeriod = tx(QT_TR_NOOP(
      "MSC.363(92), annex, section 3 (definitions): the roll period is the time between two "
      "successive maximum values of heel angle on the same side of the ship; read during the "
      "regular and the irregular roll."));
  t.imoClauseAmplitude = tx(QT_TR_NOOP(
      "MSC.363(92), annex, section 3 (definitions): the roll amplitude is the maximum value of "
      "heel angle to port or starboard side; read during the regular and the irregular roll."));
  t.imoLimitAngles = tx(QT_TR_NOOP(
      "Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 deg, "
      "whichever is greater, at each reading."));
  t.imoLimitTimes = tx(QT_TR_NOOP(
      "Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 s, "
      "whichever is greater, at each reading."));
  t.imoUncertaintyAngle = tx(
      QT_TR_NOOP("Expanded uncertainty U (GUM, k = 2) of each error: the stand's calibration, the "
                 "encoder's and the sentence's resolution."));
  t.imoUncertaintyTime = tx(QT_TR_NOOP(
      "Expanded uncertainty U (GUM, k = 2) of each error: the timing of the two reference maxima "
      "from the encoder's resolution at the peak's curvature, and the sentence's resolution."));
  t.imoReadings = tx(QT_TR_NOOP(
      "Readings (reports not used: the reference is not fixed within %1 s, by the hysteresis or "
      "the smoothing, the window precedes the run, or the roll is under %2 deg)"));
  t.imoMaxError = tx(QT_TR_NOOP("Largest error"));
  t.imoRmsError = tx(QT_TR_NOOP("RMS error"));
  t.imoBinding = tx(QT_TR_NOOP("Reading nearest its limit"));
  t.imoBindingValue = tx(QT_TR_NOOP("reading %1, error %2, limit %3, U %4"));
  t.imoDecision = tx(QT_TR_NOOP("Decision (every reading)"));
  t.imoSigma = tx(QT_TR_NOOP("Dynamic error sigma of the heel (paper's method, irregular roll)"));
  t.imoSigmaValue = tx(QT_TR_NOOP("%1 deg, U = %2 deg (k from the budget, 95 %)"));
  t.imoNoSigma = tx(QT_TR_NOOP("not analysed"));
  t.imoFailed = tx(QT_TR_NOOP("The IMO MSC.363(92) criteria could not be evaluated: %1"));
  t.imoRule = tx(QT_TR_NOOP(
      "Decision rule (ILAC-G8:09/2019, %1): a reading passes when |error| + U <= "
      "limit and fails when |error| - U > limit; the criterion passes when every reading passes "
      "and fails when one fails."));
  t.imoPass = tx(QT_TR_NOOP("pass"));
  t.imoFail = tx(QT_TR_NOOP("fail"));
  t.imoNoStatement = tx(QT_TR_NOOP("no statement"));
  t.ruleGuarded = tx(QT_TR_NOOP("guarded acceptance, guard band w = U"));
  t.ruleSimple = tx(QT_TR_NOOP("simple acceptance, w = 0"));
  t.imoVerdictRule = tx(QT_TR_NOOP(
      "Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, %1): each reading of each "
      "criterion of the profile (sections 6.1-6.4) conforms when |error| + U does not exceed its "
      "limit and does not conform when |error| - U exceeds it, U being the reading's expanded "
      "uncertainty (JCGM 100:2008, k = 2); otherwise no statement is possible for it. The item "
      "conforms when every reading of every criterion conforms, does not conform when one does "
      "not, and otherwise no statement of conformity is possible. Where a tolerance T of the "
      "dynamic error sigma is specified, sigma + U must not exceed T as well."));
  t.imoConforms = tx(QT_TR_NOOP("CONFORMS to %1: every reading of the four criteria conforms."));
  t.imoNotConforms =
      tx(QT_TR_NOOP("DOES NOT CONFORM to %1: %2 (a reading's error exceeds its "
                    "limit by more than U)."));
  t.imoInconclusive =
      tx(QT_TR_NOOP("NO STATEMENT OF CONFORMITY to %1: %2 (a reading lies within "
                    "U of its limit)."));
  t.imoSecond = tx(QT_TR_NOOP(" s"));  // the unit after a number, its space included
  t.secOpinion = tx(QT_TR_NOOP("8.1 Opinions and interpretations"));
  t.opinionMarked = tx(QT_TR_NOOP(
      "OPINION AND INTERPRETATION (ISO/IEC 17025:2017 7.8.7), not a result of the measurement: "
      "the error the item would show in service, predicted from this test, and how far the "
      "stand's result carries to the field."));
  t.opinionBasis = tx(QT_TR_NOOP(
      "Basis: the frequency response H(f) and the noise of the item estimated from the dynamic "
      "run %1 (the equalised multisine), applied to the roll the stand reproduced from a field "
      "record in run %2 (the field replay), which was also measured."));
  t.opinionPredicted = tx(QT_TR_NOOP("Predicted dynamic error σ in service"));
  t.opinionPredictedValue = tx(QT_TR_NOOP("%1, U = %2 (k = %3)"));
  t.opinionSplit = tx(QT_TR_NOOP("Of it: from the motion, from the noise"));
  t.opinionSplitValue = tx(QT_TR_NOOP("%1, %2"));
  t.opinionRoll = tx(QT_TR_NOOP("The roll it is predicted for"));
  t.opinionRollValue = tx(QT_TR_NOOP("RMS %1, peak period %2 s"));
  t.opinionUncovered =
      tx(QT_TR_NOOP("Share of that roll's variance outside the band the stand run covered (not "
                    "in the prediction)"));
  t.opinionMultisine = tx(QT_TR_NOOP("Measured σ, equalised multisine"));
  t.opinionReplay = tx(QT_TR_NOOP("Measured σ, field replay"));
  t.opinionWithU = tx(QT_TR_NOOP("%1, U = %2"));
  t.opinionEn = tx(QT_TR_NOOP("E_n = |a − b| / √(U_a² + U_b²)"));
  t.opinionEnValue =
      tx(QT_TR_NOOP("multisine–replay %1, prediction–replay %2, prediction–multisine %3"));
  t.opinionMethod = tx(QT_TR_NOOP(
      "Method: σ_pred² = ∫ |H(f) − 1|² S_roll(f) df + ∫ G_noise(f) df over the covered band "
      "(Bendat & Piersol, Random Data, 4th ed., 2010); U from the random error of H, the noise "
      "estimate and the sampling of the roll spectrum (JCGM 100:2008). E_n ≤ 1 means the two "
      "agree within their uncertainties. The prediction assumes the item linear and mounted as "
      "on the stand; a different lever arm on the ship changes it (docs/method.md)."));
  t.leverArm = tx(QT_TR_NOOP("Lever arm (the item's height above the roll axis)"));
  t.leverArmValue = tx(QT_TR_NOOP("on the stand %1, on the ship %2"));
  t.leverArmMetres = tx(QT_TR_NOOP("%1 m"));
  t.notGiven = tx(QT_TR_NOOP("not given"));
  t.opinionBasisPrediction = tx(QT_TR_NOOP(
      "Basis: the frequency response H(f) and the noise of the item estimated from the dynamic "
      "run %1, applied to the operating condition below."));
  t.opinionCondition = tx(QT_TR_NOOP("Operating condition"));
  t.opinionStand = tx(QT_TR_NOOP("Measured σ on the stand"));
  t.opinionFieldTrial = tx(QT_TR_NOOP("σ of the sea trial (as entered)"));
  t.opinionFieldTrialValue = tx(QT_TR_NOOP("%1, U not given (0 in E_n)"));
  t.opinionEnPredictionValue =
      tx(QT_TR_NOOP("stand–prediction %1, prediction–sea trial %2, stand–sea trial %3"));
  t.opinionLeverArmApplied =
      tx(QT_TR_NOOP("H moved from the stand's lever arm to the ship's before the prediction."));
  t.opinionLeverArmNotApplied = tx(QT_TR_NOOP(
      "H not moved between lever arms (both are needed): the prediction assumes the item "
      "mounted on the ship as on the stand."));
  return t;
}

const ProtocolTexts& protocolTexts(Language language) {
  static const ProtocolTexts en = ProtocolTextSource(Language::English).texts(),
                             ru = ProtocolTextSource(Language::Russian).texts();
  return language == Language::Russian ? ru : en;
}

std::optional<Language> parseLanguage(const QString& code) {
  if (code == QLatin1String("en")) return Language::English;
  if (code == QLatin1String("ru")) return Language::Russian;
  return std::nullopt;
}

QString languageCode(Language language) {
  return language == Language::Russian ? QStringLiteral("ru") : QStringLiteral("en");
}

}  // namespace rb::report
