use fuzzy_core::{Defuzz, Mf, NoFire, Ops, Options, Term, Variable, grid};
use fuzzydrive::controllers::*;
use fuzzydrive::sim::*;
use rayon::prelude::*;
use std::f64::consts::PI;

fn build(zw: f64, dz: f64, m: (f64, f64, f64), f: (f64, f64)) -> PaperController<f64> {
    let wheel = |name| Variable::new(name, -2.5, 10.0, [
        Term::new("S", Mf::triangle(-2.5, 0.0, 2.5)),
        Term::new("M", Mf::triangle(2.5, 5.0, 7.5)),
        Term::new("F", Mf::triangle(6.0, 10.0, 10.0))]);
    PaperController::<f64>::try_new(
        [Variable::new("angle_error", -PI, PI, [
            Term::new("N", Mf::triangle(-PI, -PI, 0.0)),
            Term::new("Z", Mf::triangle(-zw, 0.0, zw)),
            Term::new("P", Mf::triangle(0.0, PI, PI))]),
         Variable::new("distance", 0.0, 30.0, [
            Term::new("Z", Mf::triangle(0.0, 0.0, dz)),
            Term::new("M", Mf::triangle(m.0, m.1, m.2)),
            Term::new("F", Mf::right_shoulder(f.0, f.1))])],
        [wheel("r"), wheel("l")],
        grid(ANGLE_ERROR, [angle::N, angle::Z, angle::P], DISTANCE, [distance::F, distance::M, distance::Z], TABLES),
        Ops::MIN_MAX,
        Options::new(Defuzz::ExactCentroid).with_no_fire_all(NoFire::Value(0.0))).unwrap()
}

fn main() {
    let a: Vec<f64> = std::env::args().skip(1).map(|s| s.parse().unwrap()).collect();
    let c = build(a[0], a[1], (a[2], a[3], a[4]), (a[5], a[6]));
    let runs = a.get(7).copied().unwrap_or(300.0) as u64;
    let sa = Simulation::try_new(ROBOT, Scenario::paper_case_a(), NavigatorConfig::default(), Fuzzy::new(c)).unwrap().run(|_| {});
    let mut worst_turn: f64 = 0.0;
    let mut heading_fail = 0;
    for k in 0..72 {
        let mut sc = Scenario::paper_case_a();
        sc.start.theta_rad = -PI + (k as f64 + 1.0) * 2.0 * PI / 72.0;
        let s = Simulation::try_new(ROBOT, sc, NavigatorConfig::default(), Fuzzy::new(c)).unwrap().run(|_| {});
        if !s.reached { heading_fail += 1; }
        worst_turn = worst_turn.max(s.turned_rad);
    }
    let res: Vec<_> = (0..runs).into_par_iter().map(|seed| {
        let s = Simulation::try_new(ROBOT, {let mut sc = Scenario::paper_case_b(seed); sc.disturbance = case_b_disturbance_scaled(a.get(8).copied().unwrap_or(1.0)); sc}, NavigatorConfig::default(), Fuzzy::new(c)).unwrap().run(|_| {});
        (s.reached, s.time_to_goal_s.unwrap_or(0.0), s.path_length_m)
    }).collect();
    let ok = res.iter().filter(|r| r.0).count();
    let mt = res.iter().filter(|r| r.0).map(|r| r.1).sum::<f64>() / ok.max(1) as f64;
    let mp = res.iter().filter(|r| r.0).map(|r| r.2).fold(0.0, f64::max);
    println!("{a:?}: A reached {} t {:?} path {:.3} | headings fail {heading_fail} maxturn {worst_turn:.2} | B {ok}/{runs} mean t {mt:.2} max path {mp:.3}",
        sa.reached, sa.time_to_goal_s, sa.path_length_m);
}
