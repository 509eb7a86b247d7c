// Whether step() lets the pair pass use the near list (Workspace::near_pair). On a bed whose
// pairs stay in cache the near list saves the overlap test of every pair far from touching; on
// one whose pass waits on memory its own arrays (and the drift's check of the near gap) cost
// more than that saves. Which holds depends on the bed and the machine, and both ways give the
// same bits, so the choice is measured: windows of steps without and with the list alternate,
// and the cheaper way is kept for a long stretch before they are compared again.
#pragma once

namespace qs::core {

class NearListTuner {
 public:
  // For the next step.
  bool wanted() const { return trial() ? (step_ / kWindow) % 2 == 1 : keep_on_; }

  // The step just taken, with the near list allowed or not, took `seconds` of wall time.
  void record(bool used, double seconds) {
    if (trial()) (used ? on_s_ : off_s_) += seconds;
    if (++step_ == kTrialSteps) keep_on_ = on_s_ < kGain * off_s_;
    if (step_ == kTrialSteps + kKeepSteps) step_ = 0, on_s_ = off_s_ = 0.0;
  }

  bool keepsNearList() const { return keep_on_; }

 private:
  static constexpr int kWindow = 16;                  // steps of one way in a row
  static constexpr int kTrialSteps = 2 * 4 * kWindow;  // four windows of each way
  static constexpr int kKeepSteps = 4096;
  static constexpr double kGain = 0.98;  // the near list must save 2 % to be kept

  bool trial() const { return step_ < kTrialSteps; }

  int step_ = 0;  // within the cycle of trial and keep
  double on_s_ = 0.0, off_s_ = 0.0;
  bool keep_on_ = true;
};

}  // namespace qs::core
