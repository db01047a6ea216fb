//! `incomplete`: private types (docs/MODEL.md, "Incomplete information";
//! the extension the paper's conclusion, Sec. 9, names, after the authors'
//! companion work on incomplete games, arXiv 2212.01570, which finds that
//! "an attacker with incomplete knowledge may fail to prevent consensus
//! despite having sufficient resources to do so").
//!
//! The case: a defender that is weak or strong, only it knowing which. The
//! informed attacker knows it faces the weak defender; the uninformed one
//! believes so with the scenario's prior and learns from the replies. The
//! case is found by a seeded search over small networks (full mode only;
//! the quick mode runs the case the search finds, as shipped): the first
//! candidate where the informed attacker prevents consensus and the
//! uninformed one, at least [`MIN_PRIOR`] sure of the weak defender,
//! reaches consensus under every one of the first [`ROBUST_SEEDS`] seeds
//! of its moves. A sweep over the prior and the seeds then shows how often
//! consensus is reached.

use std::fmt::Write as _;

use rayon::prelude::*;
use rhgame::bits::Bits as _;
use rhgame::incomplete::{PlayerTypes, Types};
use rhgame::rng::SplitMix64;
use rhgame::rolling::{Run, simulate};
use rhgame::{Scenario, SolverKind};

use super::context::{Ctx, Files, Links};
use super::table::{Claim, Table, Verdict, fixed, groups, num};
use crate::LabError;

const NAME: &str = "incomplete";

/// The least prior on the weak defender the search accepts.
const MIN_PRIOR: f64 = 0.7;

/// Game seeds under which the uninformed attacker must fail, for a
/// candidate to be the case.
const ROBUST_SEEDS: u64 = 5;

/// Candidates the search tries at most.
const SEARCH_LIMIT: u64 = 3000;

/// Candidates the search evaluates at once (in parallel; the first in
/// candidate order wins, so the result does not depend on threads).
const CHUNK: u64 = 64;

/// The search's public tree budget per game: candidates beyond it are
/// skipped.
const SEARCH_NODES: u64 = 3000;

/// What the search found.
pub(crate) struct Found {
    /// The candidate's index (its seed).
    candidate: u64,
    /// Candidates tried, the found one included.
    tried: u64,
    /// True when the candidate is the shipped case.
    shipped: bool,
}

/// One grid point of the sweep: the prior on the weak defender and the
/// seeds' outcomes.
struct PriorRow {
    prior: String,
    consensus: Vec<bool>,
}

/// The experiment's results.
pub(crate) struct Incomplete {
    found: Option<Found>,
    informed: Run,
    uninformed: Run,
    prior: f64,
    rows: Vec<PriorRow>,
}

/// Tenths in `lo..=hi`, as text.
fn tenths(rng: &mut SplitMix64, lo: u64, hi: u64) -> String {
    tenths_text(rng.range(lo, hi))
}

/// `t` tenths, as text.
fn tenths_text(t: u64) -> String {
    #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
    let v = t as f64 / 10.0;
    num(v)
}

/// Candidate `seed` of the search: a scenario with a weak and a strong
/// defender type (the weak one true), as TOML.
#[expect(clippy::many_single_char_names, reason = "the scenario's own names: n, h, x, a, b, p")]
fn candidate(seed: u64) -> String {
    let mut rng = SplitMix64::new(seed);
    let kind = ["path", "star", "cycle", "complete"][rng.index(4)];
    let n = rng.range(3, 5);
    let h = rng.range(1, 2);
    let x: Vec<String> = (0..n).map(|_| format!("{:.2}", rng.next_f64() * 2.0 - 1.0)).collect();
    let (ka, ra, b, bs) =
        (tenths(&mut rng, 0, 30), tenths(&mut rng, 5, 25), tenths(&mut rng, 5, 15), tenths(&mut rng, 10, 30));
    let (kd, rd, bd) = (tenths(&mut rng, 0, 10), tenths(&mut rng, 0, 10), tenths(&mut rng, 5, 15));
    let (a, bb) = (tenths(&mut rng, 1, 10), tenths(&mut rng, 0, 10));
    let (strong_kappa, strong_rho) = (tenths(&mut rng, 10, 40), tenths(&mut rng, 5, 25));
    let p = [3u64, 5, 7, 9][rng.index(4)];
    format!(
        "[graph]\nn = {n}\nkind = \"{kind}\"\nweight = 0.2\n\n[initial]\nx = [{}]\n\n[attacker]\nkappa = {ka}\nrho = \
         {ra}\nbeta = {b}\nbeta_strong = {bs}\n\n[defender]\nkappa = {kd}\nrho = {rd}\nbeta = {bd}\n\n\
         [[defender.types]]\nname = \"weak\"\nprior = {p}\n\n[[defender.types]]\nname = \"strong\"\nprior = {}\nkappa \
         = {strong_kappa}\nrho = {strong_rho}\n\n[game]\na = {a}\nb = {bb}\nhorizon = {h}\nsteps = 12\ncluster_window \
         = 4\n",
        x.join(", "),
        tenths_text(10 - p),
        p = tenths_text(p),
    )
}

/// The scenario with the attacker told the defender's true type: the
/// complete game of the true types.
fn informed(scenario: &Scenario) -> Scenario {
    let truth = scenario.types.defender.true_params();
    let mut out = scenario.clone();
    out.model.defender = truth;
    out.types = Types { attacker: scenario.types.attacker.clone(), defender: PlayerTypes::known(truth) };
    out
}

fn play(scenario: &Scenario) -> Option<Run> {
    simulate(scenario, SolverKind::Exact.build().as_ref(), &mut []).ok()
}

/// True when candidate `seed` is the case the search looks for.
fn is_the_case(seed: u64) -> bool {
    let Ok(mut scenario) = Scenario::from_toml_str(&candidate(seed), "candidate") else { return false };
    if scenario.types.defender.types[0].prior < MIN_PRIOR {
        return false;
    }
    if play(&informed(&scenario)).is_none_or(|r| r.clusters.consensus()) {
        return false;
    }
    scenario.max_nodes = SEARCH_NODES;
    (0..ROBUST_SEEDS).all(|s| {
        scenario.seed = s;
        play(&scenario).is_some_and(|r| r.clusters.consensus())
    })
}

/// The search: the first candidate that is the case.
fn search(ctx: &Ctx<'_>, shipped: &Scenario) -> Result<Found, LabError> {
    let mut start = 0;
    while start < SEARCH_LIMIT {
        if ctx.progress.stopped() {
            return Err(LabError::Stopped);
        }
        let hit = (start..start + CHUNK).into_par_iter().find_first(|&seed| is_the_case(seed));
        if let Some(index) = hit {
            let found =
                Scenario::from_toml_str(&candidate(index), "candidate").map_err(|e| LabError::Failed(e.to_string()))?;
            let shipped = found.model == shipped.model && found.x0 == shipped.x0 && found.types == shipped.types;
            return Ok(Found { candidate: index, tried: index + 1, shipped });
        }
        start += CHUNK;
    }
    Err(LabError::Failed(format!("the search found no case among {SEARCH_LIMIT} candidates")))
}

pub(crate) fn run(ctx: &Ctx, files: &mut Files) -> Result<Incomplete, LabError> {
    let sweep = ctx.sweep("incomplete.sweep.toml")?;
    let (file, text) = super::context::built_in("incomplete.toml");
    let text = match ctx.examples {
        Some(dir) => std::fs::read_to_string(dir.join("incomplete.toml"))
            .map_err(|e| LabError::io(format!("cannot read {}", dir.join("incomplete.toml").display()), e))?,
        None => text.map_err(|e| LabError::Input(format!("{file}: {e}")))?,
    };
    let case = Scenario::from_toml_str(&text, "examples/paper/incomplete.toml")?;
    let found = if ctx.quick { None } else { Some(search(ctx, &case)?) };
    let informed_run =
        play(&informed(&case)).ok_or_else(|| LabError::Failed("the informed run could not be solved".to_string()))?;
    let uninformed_run =
        play(&case).ok_or_else(|| LabError::Failed("the uninformed run could not be solved".to_string()))?;
    let outcomes = ctx.runs(&sweep, |case, _, r| (sweep.locate(case).0, r.clusters.consensus()))?;
    let mut rows: Vec<PriorRow> =
        sweep.points.iter().map(|p| PriorRow { prior: p.columns[0].clone(), consensus: Vec::new() }).collect();
    for (point, consensus) in outcomes {
        rows[point].consensus.push(consensus);
    }
    let prior = case.types.defender.types[0].prior;
    let uninformed_title = format!("Uninformed attacker (weak with prior {})", num(prior));
    for (name, title, r) in [
        ("informed", "Informed attacker (the defender is weak)", &informed_run),
        ("uninformed", uninformed_title.as_str(), &uninformed_run),
    ] {
        files.chart(&format!("states-{name}"), &rhgame_plot::states_chart(r, &format!("{title}: agent states")))?;
        files.chart(
            &format!("edges-{name}"),
            &rhgame_plot::edges_chart(&case, r, &format!("{title}: edges of G^D_k")),
        )?;
    }
    if let Some(chart) =
        rhgame_plot::beliefs_chart(&case, &uninformed_run, "Uninformed attacker: its belief in each defender type")
    {
        files.chart("beliefs-uninformed", &chart)?;
    }
    let mut table = Table::new(&["prior_weak", "seeds", "consensus", "fraction"]);
    for row in &rows {
        let yes = row.consensus.iter().filter(|&&c| c).count();
        #[expect(clippy::cast_precision_loss, reason = "a few dozen seeds")]
        let fraction = yes as f64 / row.consensus.len().max(1) as f64;
        table.push(vec![row.prior.clone(), row.consensus.len().to_string(), yes.to_string(), num(fraction)]);
    }
    files.table("priors.csv", &table)?;
    Ok(Incomplete { found, informed: informed_run, uninformed: uninformed_run, prior, rows })
}

impl Incomplete {
    fn attacks(run: &Run) -> (u32, u32, u32) {
        run.steps.iter().fold((0, 0, 0), |(s, n, d), step| {
            (s + step.actions.strong.count(), n + step.actions.normal.count(), d + step.actions.recovered.count())
        })
    }

    fn claims(&self) -> Vec<Claim> {
        let informed = &self.informed.clusters;
        let uninformed = &self.uninformed.clusters;
        let mut out = vec![
            Claim::new(
                "the informed attacker prevents consensus",
                "more than one link cluster",
                format!("link clusters {}", groups(&informed.by_links)),
                !informed.consensus(),
            ),
            Claim::new(
                format!(
                    "the uninformed attacker (prior {} on the weak defender, game seed 0) does not",
                    num(self.prior)
                ),
                "one link cluster",
                format!("link clusters {}", groups(&uninformed.by_links)),
                uninformed.consensus(),
            ),
        ];
        if let Some(found) = &self.found {
            out.push(Claim::new(
                "the search's first case is the shipped one",
                "the first candidate with both outcomes is the shipped case",
                format!("candidate {} of {}", found.candidate, found.tried),
                found.shipped,
            ));
        }
        out
    }

    pub(crate) fn verdict(&self) -> Verdict {
        let claims = self.claims();
        let text: Vec<String> = claims
            .iter()
            .map(|c| format!("{} ({}): {}", c.statement, c.rhgame, if c.holds { "holds" } else { "fails" }))
            .collect();
        Verdict::of(claims, text.join("; "))
    }

    pub(crate) fn section(&self, links: Links) -> String {
        let mut s = String::new();
        s.push_str(
            "Configuration: `examples/paper/incomplete.toml` and `incomplete.sweep.toml`. Not in the paper: its \
             conclusion names incomplete information as an extension, and the authors' companion work on \
             incomplete games (arXiv 2212.01570) finds that \"an attacker with incomplete knowledge may fail to \
             prevent consensus despite having sufficient resources to do so\". Here the defender is weak or \
             strong (docs/MODEL.md, \"Incomplete information\"); nature drew the weak type. The informed attacker \
             plays the complete game against the weak defender; the uninformed one believes the defender weak \
             with the prior, and updates its belief from the replies by Bayes' rule.\n\n",
        );
        match &self.found {
            Some(found) => {
                let _ = write!(
                    s,
                    "**How the case was found.** A seeded search over small networks (paths, stars, cycles and \
                     complete graphs of 3 to 5 agents, h = 1 or 2, energies and weights drawn in tenths, candidate \
                     i drawn by SplitMix64 from seed i): the first candidate where the informed attacker prevents \
                     consensus while the uninformed one, at least {MIN_PRIOR} sure of the weak defender, reaches \
                     consensus under each of the game seeds 0 to {}. It is candidate {} ({} tried){}.\n\n",
                    ROBUST_SEEDS - 1,
                    found.candidate,
                    found.tried,
                    if found.shipped { ", the case shipped" } else { "; it is not the case shipped" },
                );
            }
            None => s.push_str(
                "**How the case was found.** By the seeded search the full run makes (`rhgame reproduce \
                 incomplete`, without `--quick`): see the full report.\n\n",
            ),
        }
        let mut figures: Vec<(String, String)> = ["informed", "uninformed"]
            .iter()
            .flat_map(|n| {
                [(format!("states-{n}.png"), format!("{n}: states")), (format!("edges-{n}.png"), format!("{n}: edges"))]
            })
            .collect();
        figures.push(("beliefs-uninformed.png".to_string(), "uninformed: beliefs".to_string()));
        s.push_str(&super::context::image_grid(links, NAME, &figures, 2));
        let mut t = Table::new(&["attacker", "link clusters", "consensus", "strong", "normal", "recoveries"]);
        for (name, r) in [("informed", &self.informed), ("uninformed", &self.uninformed)] {
            let (st, no, re) = Self::attacks(r);
            t.push(vec![
                name.to_string(),
                groups(&r.clusters.by_links),
                if r.clusters.consensus() { "yes" } else { "no" }.to_string(),
                st.to_string(),
                no.to_string(),
                re.to_string(),
            ]);
        }
        let _ = write!(s, "\n**rhgame**:\n\n{}\n", t.markdown());
        let weak = |k: usize| self.uninformed.beliefs.get(k).map_or(f64::NAN, |b| b.defender[0]);
        let last = self.uninformed.beliefs.len().saturating_sub(1);
        #[expect(clippy::float_cmp, reason = "a belief that never moved is the prior itself")]
        let moved = weak(0) != weak(last);
        if moved {
            let _ = writeln!(
                s,
                "\nThe uninformed attacker's belief in the weak defender goes from {} to {} over the run \
                 (`beliefs-uninformed.png`).",
                fixed(weak(0), 3),
                fixed(weak(last), 3)
            );
        } else {
            let _ = writeln!(
                s,
                "\nAlong this run both defender types play alike, so the uninformed attacker's belief stays at its \
                 prior {} (`beliefs-uninformed.png`): it plays against the mixture of both types throughout, and \
                 does not keep the weak defender's network apart.",
                fixed(weak(0), 3)
            );
        }
        let mut p = Table::new(&["prior on the weak defender", "game seeds", "consensus reached"]);
        for row in &self.rows {
            let yes = row.consensus.iter().filter(|&&c| c).count();
            #[expect(clippy::cast_precision_loss, reason = "a few dozen seeds")]
            let fraction = yes as f64 / row.consensus.len().max(1) as f64;
            p.push(vec![row.prior.clone(), row.consensus.len().to_string(), format!("{yes} ({})", fixed(fraction, 2))]);
        }
        let _ = write!(
            s,
            "\nThe uninformed attacker over priors and game seeds (`priors.csv`; the informed attacker prevents \
             consensus):\n\n{}\n",
            p.markdown()
        );
        let v = self.verdict();
        s.push_str(&v.markdown());
        s
    }
}
