//! `spinet optimize`'s command line: the options, which method takes which, and their checks.

use crate::cli::{parse_duration, Compile};
use crate::sweep::parse_bounds;
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// Bounds on what a command line can ask for (memory, threads).
pub(super) const MAX_PARTICLES: usize = 100_000;
pub(super) const MAX_JOBS: usize = 256;

#[derive(Args)]
pub struct OptimizeArgs {
    pub(super) file: PathBuf,
    /// A parameter to tune within [LO, HI], `NAME=LO:HI` (units allowed: `Theta_ES_h=100 deg:130 deg`);
    /// repeatable. NAME is what `--set` takes. PI² takes NAME alone and starts from the
    /// network's value; `module.param[*]` is every element of a list parameter.
    #[arg(long = "param", value_name = "NAME[=LO:HI]", value_parser = parse_param, required = true)]
    pub(super) params: Vec<Param>,
    /// Maximise this report figure (`robot.speed`) or signal (its value at the end), or a
    /// weighted sum of them (`'robot.speed - 0.1*robot.energy'`).
    #[arg(
        long,
        value_name = "NAME",
        conflicts_with = "minimize",
        required_unless_present = "minimize"
    )]
    pub(super) maximize: Option<String>,
    /// Minimise this report figure or signal, or a weighted sum of them
    /// (`'robot.ankle_torque + 0.5*robot.hip_torque'`).
    #[arg(long, value_name = "NAME")]
    pub(super) minimize: Option<String>,
    /// A rollout fails unless NAME (a report figure or signal) ends within the bound:
    /// `'robot.peak_torque<=150'` (SI); repeatable.
    #[arg(long, value_name = "NAME<=VALUE")]
    pub(super) constraint: Vec<String>,
    /// Start every rollout from the network's state at this time instead of t = 0: the
    /// network (with --set/--set-file, the optimised parameters at their network values) runs
    /// this long once, and each rollout restores that snapshot, takes its own parameter values
    /// and runs --duration more. For controller parameters: what shapes a module's state when
    /// it is built (a body's dimensions) comes back with the snapshot.
    #[arg(long, value_parser = parse_duration, value_name = "TIME")]
    pub(super) from: Option<f64>,
    /// Change parameters during the --from warm-up, as `spinet run --at` does (repeatable;
    /// each time before --from; `@FILE.yaml` is a set-file's lines): e.g. walk one gait,
    /// switch to another and start the rollouts from there. The rollouts run with every
    /// change in force.
    #[arg(long = "at", value_name = "TIME:PATH=VALUE[,...]", value_parser = crate::run::parse_at)]
    pub(super) at: Vec<crate::run::AtChange>,
    /// Simulated time of each rollout [default: the network's `duration:`, else 10 s].
    #[arg(long, value_parser = parse_duration)]
    pub(super) duration: Option<f64>,
    /// The optimiser: particle swarm, EM-based reinforcement learning (PoWER) or PI²-WG.
    #[arg(long, value_enum, default_value_t = Method_::Pso)]
    pub(super) method: Method_,
    /// PSO: particles in the swarm [default: 20].
    #[arg(long)]
    pub(super) particles: Option<usize>,
    /// Iterations (PSO: the first evaluates the random start; EM: at most, see --tol).
    #[arg(long, default_value_t = 30)]
    pub(super) iterations: usize,
    /// EM, PI²: perturbed rollouts per iteration (PI²'s K), θ itself is run as well [default: 10].
    #[arg(long)]
    pub(super) rollouts_per_iteration: Option<usize>,
    /// EM: K, how many of the best rollouts so far make the update [default: 5].
    #[arg(long, value_name = "K")]
    pub(super) best: Option<usize>,
    /// EM: σ of the exploration at the start, a fraction of each --param range [default: 0.1].
    #[arg(long)]
    pub(super) sigma: Option<f64>,
    /// EM: σ is multiplied by this after each iteration [default: 0.95].
    #[arg(long)]
    pub(super) sigma_decay: Option<f64>,
    /// EM: converged when θ moves less than this (a fraction of each range) 3 updates in a row
    /// [default: 1e-4].
    #[arg(long)]
    pub(super) tol: Option<f64>,
    /// EM: a rollout that falls ends there and returns the objective as it stands (what it
    /// earned until the fall, as the seed's step term R_s rewards the steps achieved), instead
    /// of failing with 0.
    #[arg(long)]
    pub(super) score_falls: bool,
    /// PI²: ρ at the start; Σ_d = f_d·ρ·I in the parameters' SI units squared [default: 0.01].
    #[arg(long)]
    pub(super) rho: Option<f64>,
    /// PI²: ρ after --rho-updates updates, falling linearly [default: 1e-4, the seed's].
    #[arg(long)]
    pub(super) rho_end: Option<f64>,
    /// PI²: updates over which ρ falls [default: 2/3 of --iterations, the seed's 1,000 of 1,500].
    #[arg(long)]
    pub(super) rho_updates: Option<usize>,
    /// PI²: the noise factor f_d of the parameters whose name starts with PREFIX (the longest
    /// prefix wins; default 1), `PREFIX=F`, repeatable (seed: 2, 3, 1, 5 for q1 … q4).
    #[arg(long = "noise", value_name = "PREFIX=F", value_parser = parse_prefixed)]
    pub(super) noise: Vec<(String, String)>,
    /// PI²: the phase signal s of the Bezier coefficients (`module.param[i]`) whose name starts
    /// with PREFIX, `PREFIX=SIGNAL`, repeatable; their noise is projected onto g̃(s, ṡ).
    #[arg(long = "phase", value_name = "PREFIX=SIGNAL", value_parser = parse_prefixed)]
    pub(super) phase: Vec<(String, String)>,
    /// PI²: a signal integrated over each time step as its cost q_i [default: none, q = 0].
    #[arg(long, value_name = "SIGNAL")]
    pub(super) cost_rate: Option<String>,
    /// PI²: r of the control cost R_d = r·I [default: 0].
    #[arg(long)]
    pub(super) control_cost: Option<f64>,
    /// PI²: the length of a time step i [default: 10 ms, the seed's dt].
    #[arg(long, value_parser = parse_duration)]
    pub(super) time_step: Option<f64>,
    /// PI²: the cost of falling at the start; a fall at time t costs it × (T − t)/T, paid in
    /// the time steps not walked [default: 1000].
    #[arg(long)]
    pub(super) fall_cost: Option<f64>,
    /// PI²: K_P of the basis g̃ [default: 500, the seed's gain].
    #[arg(long)]
    pub(super) kp: Option<f64>,
    /// PI²: K_D of the basis g̃ [default: 50, the seed's gain].
    #[arg(long)]
    pub(super) kd: Option<f64>,
    /// Seed of the optimiser's random numbers.
    #[arg(long, default_value_t = 1)]
    pub(super) seed: u64,
    /// Continue the optimisation logged in --out (`rollouts.csv`), with the options and --seed
    /// it was started with, up to --iterations in all (not PI²: its log lacks the time steps).
    #[arg(long)]
    pub(super) resume: bool,
    /// Run the whole optimisation this many times, with seeds --seed, --seed + 1, …, each
    /// into `run<k>/` of --out, and draw the learning curves' mean and range (`learning.png`,
    /// `learning.csv`).
    #[arg(long, default_value_t = 1)]
    pub(super) repeat: usize,
    /// PSO: inertia weight ω [default: 0.7298].
    #[arg(long)]
    pub(super) inertia: Option<f64>,
    /// PSO: attraction to the particle's own best, c1 [default: 1.49618].
    #[arg(long)]
    pub(super) c1: Option<f64>,
    /// PSO: attraction to the swarm's best, c2 [default: 1.49618].
    #[arg(long)]
    pub(super) c2: Option<f64>,
    /// Parallel rollouts [default: the number of cores]; the results do not depend on it.
    #[arg(long)]
    pub(super) jobs: Option<usize>,
    /// Output folder [default: out/<network>/optimize].
    #[arg(long, value_name = "DIR")]
    pub(super) out: Option<PathBuf>,
    #[command(flatten)]
    pub(super) compile: Compile,
}

impl OptimizeArgs {
    pub(super) fn particles(&self) -> usize {
        self.particles.unwrap_or(20)
    }
    pub(super) fn rollouts_per_iteration(&self) -> usize {
        self.rollouts_per_iteration.unwrap_or(10)
    }
    pub(super) fn best(&self) -> usize {
        self.best.unwrap_or(5)
    }
    pub(super) fn sigma(&self) -> f64 {
        self.sigma.unwrap_or(0.1)
    }
    pub(super) fn sigma_decay(&self) -> f64 {
        self.sigma_decay.unwrap_or(0.95)
    }
    pub(super) fn tol(&self) -> f64 {
        self.tol.unwrap_or(1e-4)
    }

    /// An option given that `--method` does not take, with the methods that take it.
    pub(super) fn foreign_option(&self) -> Option<(&'static str, &'static str)> {
        use Method_::*;
        let options: [(&str, bool, &[Method_]); 19] = [
            ("--particles", self.particles.is_some(), &[Pso]),
            ("--inertia", self.inertia.is_some(), &[Pso]),
            ("--c1", self.c1.is_some(), &[Pso]),
            ("--c2", self.c2.is_some(), &[Pso]),
            (
                "--rollouts-per-iteration",
                self.rollouts_per_iteration.is_some(),
                &[Em, Pi2],
            ),
            ("--best", self.best.is_some(), &[Em]),
            ("--sigma", self.sigma.is_some(), &[Em]),
            ("--sigma-decay", self.sigma_decay.is_some(), &[Em]),
            ("--tol", self.tol.is_some(), &[Em]),
            ("--score-falls", self.score_falls, &[Em]),
            ("--rho", self.rho.is_some(), &[Pi2]),
            ("--rho-end", self.rho_end.is_some(), &[Pi2]),
            ("--rho-updates", self.rho_updates.is_some(), &[Pi2]),
            ("--noise", !self.noise.is_empty(), &[Pi2]),
            ("--phase", !self.phase.is_empty(), &[Pi2]),
            ("--cost-rate", self.cost_rate.is_some(), &[Pi2]),
            ("--control-cost", self.control_cost.is_some(), &[Pi2]),
            ("--time-step", self.time_step.is_some(), &[Pi2]),
            (
                "--fall-cost / --kp / --kd",
                self.fall_cost.is_some() || self.kp.is_some() || self.kd.is_some(),
                &[Pi2],
            ),
        ];
        options
            .iter()
            .find(|(_, given, m)| *given && !m.contains(&self.method))
            .map(|(o, _, m)| {
                let names = if m == &[Pso] {
                    "pso"
                } else if m == &[Em] {
                    "em"
                } else if m == &[Pi2] {
                    "pi2"
                } else {
                    "em and pi2"
                };
                (*o, names)
            })
    }
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub(super) enum Method_ {
    Pso,
    Em,
    Pi2,
}

impl Method_ {
    pub(super) fn name(self) -> &'static str {
        match self {
            Method_::Pso => "pso",
            Method_::Em => "em",
            Method_::Pi2 => "pi2",
        }
    }
}

#[derive(Clone, Debug)]
pub(super) struct Param {
    pub(super) name: String,
    /// [LO, HI] (PSO and EM); None: PI², from the network's value.
    pub(super) range: Option<(f64, f64)>,
    pub(super) unit: String,
    /// PI²: the network's value (SI), read after compiling.
    pub(super) value: f64,
}

fn parse_param(s: &str) -> Result<Param, String> {
    let Some((name, range)) = s.split_once('=') else {
        return Ok(Param {
            name: s.trim().to_string(),
            range: None,
            unit: String::new(),
            value: f64::NAN,
        });
    };
    let (lo, hi) = range
        .split_once(':')
        .ok_or_else(|| format!("`{s}` is not NAME=LO:HI"))?;
    let (lo, hi, unit) = parse_bounds(s, lo, hi)?;
    if lo >= hi {
        return Err(format!("`{s}`: LO must be below HI"));
    }
    Ok(Param {
        name: name.trim().to_string(),
        range: Some((lo, hi)),
        unit,
        value: f64::NAN,
    })
}

impl Param {
    /// Where a rollout starts: the middle of the range, or (PI²) the network's value.
    pub(super) fn start(&self) -> f64 {
        match self.range {
            Some((lo, hi)) => 0.5 * (lo + hi),
            None => self.value,
        }
    }
}

/// `PREFIX=VALUE` of `--noise` and `--phase`.
fn parse_prefixed(s: &str) -> Result<(String, String), String> {
    match s.split_once('=') {
        Some((k, v)) if !k.trim().is_empty() && !v.trim().is_empty() => {
            Ok((k.trim().to_string(), v.trim().to_string()))
        }
        _ => Err(format!("`{s}` is not PREFIX=VALUE")),
    }
}

/// The options EM needs and takes.
pub(super) fn check_em(a: &OptimizeArgs) -> Result<(), String> {
    if a.maximize.is_none() {
        return Err(
            "--method em maximises a return (a reward ≥ 0, negative values count as 0): \
             use --maximize"
                .into(),
        );
    }
    if !(1..=MAX_PARTICLES).contains(&a.rollouts_per_iteration()) {
        return Err(format!(
            "--rollouts-per-iteration must be 1..{MAX_PARTICLES}"
        ));
    }
    if !(1..=MAX_PARTICLES).contains(&a.best()) {
        return Err(format!("--best must be 1..{MAX_PARTICLES}"));
    }
    if !(a.sigma() > 0.0 && a.sigma() <= 1.0) {
        return Err(format!(
            "--sigma must be in (0, 1] (a fraction of each --param range), not {}",
            a.sigma()
        ));
    }
    if !(a.sigma_decay() > 0.0 && a.sigma_decay() <= 1.0) {
        return Err(format!(
            "--sigma-decay must be in (0, 1], not {}",
            a.sigma_decay()
        ));
    }
    if !(a.tol() >= 0.0 && a.tol().is_finite()) {
        return Err(format!("--tol must be ≥ 0, not {}", a.tol()));
    }
    Ok(())
}

/// The options PI² needs and takes.
pub(super) fn check_pi2(a: &OptimizeArgs) -> Result<(), String> {
    if a.resume {
        return Err(
            "--resume: PI² updates from every rollout's time steps, which rollouts.csv does \
             not keep; continue from θ instead: --set-file <out>/theta.yaml"
                .into(),
        );
    }
    if a.minimize.is_none() {
        return Err("--method pi2 minimises a cost: use --minimize (the terminal cost φ)".into());
    }
    if !(1..=MAX_PARTICLES).contains(&a.rollouts_per_iteration()) {
        return Err(format!(
            "--rollouts-per-iteration must be 1..{MAX_PARTICLES}"
        ));
    }
    for (name, v) in [("--rho", a.rho), ("--rho-end", a.rho_end)] {
        if v.is_some_and(|v| !(v > 0.0 && v.is_finite())) {
            return Err(format!("{name} must be a positive number"));
        }
    }
    for (name, v) in [
        ("--control-cost", a.control_cost),
        ("--fall-cost", a.fall_cost),
        ("--kp", a.kp),
        ("--kd", a.kd),
    ] {
        if v.is_some_and(|v| !(v >= 0.0 && v.is_finite())) {
            return Err(format!("{name} must be ≥ 0"));
        }
    }
    for (p, f) in &a.noise {
        if !f.parse::<f64>().is_ok_and(|f| f > 0.0 && f.is_finite()) {
            return Err(format!(
                "--noise {p}={f}: the factor must be a positive number"
            ));
        }
    }
    Ok(())
}
