#pragma once
/// The loop's time. A simulation's frames follow one another at once, frame
/// k at k dt (SimulatedClock); a real robot's loop waits for each frame's
/// time on the wall clock (another clock).

namespace tfservo::experiment
{
class Clock
{
   public:
	virtual ~Clock() = default;
	/// Frame k's time (s) from the run's start.
	virtual double frameTime(int k) const = 0;
	/// Returns when frame k is due.
	virtual void awaitFrame(int k) = 0;
};

/// Frame k at k * period, due at once.
class SimulatedClock final : public Clock
{
   public:
	explicit SimulatedClock(double period_s) : period_s_(period_s) {}
	double frameTime(int k) const override { return k * period_s_; }
	void awaitFrame(int) override {}

   private:
	double period_s_;
};

}  // namespace tfservo::experiment
