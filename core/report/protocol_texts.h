#pragma once
// Private to core/report: every fixed text of the protocol, in English and Russian.
#include <QString>

namespace rb::report {

enum class Language;

struct ProtocolTexts {
  QString title, protocolNo, pageOf, endOfReport, amendment, clause;
  QString secLab, secCustomer, secItem, secDates, secMethod, secResults, secDeviations,
      secConformity, secAuthorisation;
  QString name, address, contact, location, notStated;
  QString deviceType, model, manufacturer, serial, firmware, description, condition;
  QString received, tested, issued, sampling, samplingText;
  QString method, methodText, software, parameters, stand, calibration, encoderUncertainty,
      environment, profile, operatorName;
  QString staticOffset, staticOffsetValue, dynamicBias, totalError;
  QString results, sigma, ci, dof, bias, biasUncertainty, bandRms, record, lag, latency,
      motionShare, checks, drift, hfNoise, flags, peaks, linearity, linearityHeaders, linearityNote,
      linearitySummary, yes, no, noStatement, diagnostics;
  QString relateOnly, external, externalImported;
  QString decisionRule, conforms, notConforms, inconclusive, noTolerance, linearityFailed;
  QString expanded, expandedValue, runIncomplete;
  QString noLinearity, runStatus, noProgram, revision, integrity, noDynamic, none;
  QString authorisedBy, signedWith, testCertificate, notSigned;
  QString psdTitle, frequency, psdUnit, amplitudeTitle, amplitudeUnit, target, reproduced, band;
  QString transferTitle, transferUnit, gainName, coherenceName, phaseTitle, phaseUnit, phaseName;
  QString recHeading, recIntro, recSessionId, recFile, recDigest, recThrough, recReported,
      recDynamic, recLinearity, recNone, recCheck, recDescribe;
  QString recordValue, bandValue, lagValue, secondsValue, peakValue, flagDrift, flagNoise;
  // The IMO MSC.363(92) profile's criteria (protocol_imo.cpp).
  QString imoHeading, imoIntro, imoLabSet, imoParameters, imoHeel, imoPeriod, imoAmpPort,
      imoAmpStbd, imoClauseHeel, imoClausePeriod, imoClauseAmplitude, imoLimitAngles, imoLimitTimes,
      imoUncertaintyAngle, imoUncertaintyTime, imoReadings, imoMaxError, imoRmsError, imoBinding,
      imoBindingValue, imoDecision, imoSigma, imoSigmaValue, imoNoSigma, imoFailed, imoRule,
      imoPass, imoFail, imoNoStatement, imoVerdictRule, imoConforms, imoNotConforms,
      imoInconclusive, ruleGuarded, ruleSimple, imoSecond;
  // The sensor's noise at rest (protocol_rest.cpp).
  QString restHeading, restRecordValue, restWhite, restBias, restBiasValue, restWalk, restMinimum,
      restMinimumValue, restBudget, restBudgetValue, restNotFitted, restPlotTitle, restTau,
      restSigma, restSeries, restMethod;
  // Opinions and interpretations (protocol_opinion.cpp).
  QString secOpinion, opinionMarked, opinionBasis, opinionPredicted, opinionPredictedValue,
      opinionSplit, opinionSplitValue, opinionRoll, opinionRollValue, opinionUncovered,
      opinionMultisine, opinionReplay, opinionWithU, opinionEn, opinionEnValue, opinionMethod;
  // The lever arms (method section and 8.1) and the results page's prediction in 8.1.
  QString leverArm, leverArmValue, leverArmMetres, notGiven, opinionBasisPrediction,
      opinionCondition, opinionStand, opinionFieldTrial, opinionFieldTrialValue,
      opinionEnPredictionValue, opinionLeverArmApplied, opinionLeverArmNotApplied;
};

const ProtocolTexts& protocolTexts(Language language);

}  // namespace rb::report
