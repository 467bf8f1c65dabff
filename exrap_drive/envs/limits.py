"""What a world may be asked to run: bounds shared by the scenario files (experiments/schema.py)
and the gymnasium environments (envs/gym.py), and the drive world's `[traffic]` table, so both
doors check the same things in the same words. The documented maxima (README, "Scenario
files") are these constants.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, StringConstraints, model_validator

MAX_STEPS = 100_000  # skill steps per episode
MAX_SEEDS = 10_000  # episodes per run (seeds 0..N-1)
MAX_SEED = 1_000_000_000  # a seed's value (the setting is 1000 + seed, a 32-bit SUMO seed)
MAX_SCALE = 50  # active instructions per episode
MAX_FLEET = 8  # vehicles of one drive world (a colour each)
MIN_TRAFFIC_PERIOD_S = 0.5  # randomTrips -p: at most 2 background vehicles a second
MAX_TRAFFIC_PERIOD_S = 3600.0
MAX_HORIZON_S = 86_400  # a day of background traffic
MAX_VEHICLES = 50_000  # horizon_s / period: vehicles randomTrips would generate
STRICT = ConfigDict(strict=True, extra="forbid", allow_inf_nan=False)


PathText = Annotated[str, StringConstraints(min_length=1, max_length=4096)]


class TrafficSpec(BaseModel):
    """`[traffic]` (drive): randomTrips' period and how much traffic to generate, or the
    scenario's own route and additional files (signal programs, vehicle types) with what a
    seed varies in them; the warm-up before the ego departs; sumo-gui."""

    model_config = STRICT
    period: Annotated[float, Field(ge=MIN_TRAFFIC_PERIOD_S, le=MAX_TRAFFIC_PERIOD_S)] = 1.5
    horizon_s: Annotated[int, Field(ge=1, le=MAX_HORIZON_S)] = 7200
    gui: bool = False
    routes: Annotated[list[PathText], Field(min_length=1, max_length=50)] | None = None
    additional: Annotated[list[PathText], Field(max_length=50)] = []
    depart_jitter_s: Annotated[float, Field(ge=0.0, le=MAX_HORIZON_S)] = 0.0
    demand_scale: Annotated[float, Field(gt=0.0, le=10.0)] = 1.0
    warmup_s: Annotated[int, Field(ge=0, le=MAX_HORIZON_S)] = 60

    @model_validator(mode="after")
    def _vehicles(self) -> TrafficSpec:
        if self.routes is None and ({"depart_jitter_s", "demand_scale"} & self.model_fields_set):
            raise ValueError("depart_jitter_s and demand_scale vary the scenario's own demand: give 'routes'")
        if self.routes is not None and ({"period", "horizon_s"} & self.model_fields_set):
            raise ValueError("give either randomTrips' 'period' and 'horizon_s', or the scenario's own 'routes'")
        if self.horizon_s / self.period > MAX_VEHICLES:
            raise ValueError(f"horizon_s / period would generate {self.horizon_s / self.period:.0f} vehicles;"
                             f" at most {MAX_VEHICLES}")
        return self
