//! Times three QP solvers on 2000 random problems shaped like the qp mode's
//! (7 variables, 3 damper rows, 7 two-sided joint bounds).
use std::time::Instant;
struct Lcg(u64);
impl Lcg { fn u(&mut self)->f64{ self.0=self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); ((self.0>>11) as f64)/((1u64<<53) as f64) - 0.5 } }
fn problem(rng:&mut Lcg)->(Vec<Vec<f64>>,Vec<f64>,Vec<Vec<f64>>,Vec<f64>,Vec<f64>){
    // P (7x7 dense upper), q, A rows (m x 7), l, u
    let n=7; let eps=1e-3;
    let j:Vec<Vec<f64>>=(0..3).map(|_|(0..n).map(|_|rng.u()).collect()).collect();
    let v:Vec<f64>=(0..3).map(|_|0.05*rng.u()).collect();
    let mut p=vec![vec![0.0;n];n];
    for a in 0..n{for b in 0..n{ p[a][b]=(0..3).map(|r|j[r][a]*j[r][b]).sum::<f64>() + if a==b {eps} else {0.0}; }}
    let q:Vec<f64>=(0..n).map(|a| -(0..3).map(|r|j[r][a]*v[r]).sum::<f64>()).collect();
    let mut arows=vec![]; let mut l=vec![]; let mut u=vec![];
    for _ in 0..3 { arows.push((0..n).map(|_|rng.u()*0.3).collect::<Vec<f64>>()); l.push(-0.01); u.push(f64::INFINITY); }
    for i in 0..n { let mut r=vec![0.0;n]; r[i]=1.0; arows.push(r); l.push(-1.0); u.push(1.0); }
    (p,q,arows,l,u)
}
fn main(){
    let mut rng=Lcg(1); let probs:Vec<_>=(0..2000).map(|_|problem(&mut rng)).collect();
    // clarabel
    use clarabel::algebra::*; use clarabel::solver::*;
    let t=Instant::now(); let mut ok=0;
    for (p,q,a,l,u) in &probs {
        let n=7;
        let pm=CscMatrix::from(&(0..n).map(|r|(0..n).map(|c| if c>=r {p[r][c]} else {0.0}).collect::<Vec<f64>>()).collect::<Vec<_>>());
        // clarabel: A x + s = b, s in cone. l <= a x <= u -> -a x <= -l ; a x <= u (skip inf)
        let mut rows=vec![]; let mut b=vec![];
        for (i,r) in a.iter().enumerate(){ rows.push(r.iter().map(|x|-x).collect::<Vec<f64>>()); b.push(-l[i]); if u[i].is_finite(){ rows.push(r.clone()); b.push(u[i]); } }
        let am=CscMatrix::from(&rows);
        let cones=[NonnegativeConeT(b.len())];
        let settings=DefaultSettingsBuilder::default().verbose(false).build().unwrap();
        let mut s=DefaultSolver::new(&pm,q,&am,&b,&cones,settings).unwrap(); s.solve();
        if matches!(s.solution.status, SolverStatus::Solved) {ok+=1;}
    }
    println!("clarabel cold: {:.1} us/solve ({} solved of {})", t.elapsed().as_secs_f64()*1e6/probs.len() as f64, ok, probs.len());
    // osqp warm (setup once, update)
    use osqp::{CscMatrix as OC, Problem, Settings};
    let (p0,q0,a0,l0,u0)=&probs[0];
    let n=7;
    let pu:Vec<Vec<f64>>=(0..n).map(|r|(0..n).map(|c| if c>=r {p0[r][c]} else {0.0}).collect()).collect();
    let settings=Settings::default().verbose(false).eps_abs(1e-9).eps_rel(1e-9).polish(true).max_iter(20000);
    let t=Instant::now(); let mut okc=0;
    for (p,q,a,l,u) in &probs { let pu:Vec<Vec<f64>>=(0..n).map(|r|(0..n).map(|c| if c>=r {p[r][c]} else {0.0}).collect()).collect();
        let mut prob=Problem::new(OC::from(&pu).into_upper_tri(), q, OC::from(a), l, u, &settings).unwrap(); let r=prob.solve(); if r.x().is_some(){okc+=1;} }
    println!("osqp cold: {:.1} us/solve ({} ok)", t.elapsed().as_secs_f64()*1e6/probs.len() as f64, okc);
    let mut prob=Problem::new(OC::from(&pu).into_upper_tri(), q0, OC::from(a0), l0, u0, &settings).unwrap();
    let t=Instant::now(); let mut okw=0;
    for (p,q,a,l,u) in &probs { let pu:Vec<Vec<f64>>=(0..n).map(|r|(0..n).map(|c| if c>=r {p[r][c]} else {0.0}).collect()).collect();
        prob.update_P(OC::from(&pu).into_upper_tri()); prob.update_A(OC::from(a)); prob.update_lin_cost(q); prob.update_bounds(l,u); let r=prob.solve(); if r.x().is_some(){okw+=1;} }
    println!("osqp warm (update + solve, eps 1e-9): {:.1} us/solve ({} ok)", t.elapsed().as_secs_f64()*1e6/probs.len() as f64, okw);
    let _=(l0,u0);
    // nullpath's dense dual active set (Goldfarb-Idnani), cold each time.
    let mut qp = nullpath::control::qp::DenseQp::new(n, 32);
    let t=Instant::now(); let mut okn=0;
    for (p,q,a,l,u) in &probs {
        qp.h = nalgebra::DMatrix::from_fn(n,n,|r,c| p[r][c]);
        qp.c = nalgebra::DVector::from_column_slice(q);
        qp.rows = 0;
        for (i,r) in a.iter().enumerate() {
            qp.push_row(r.iter().copied(), l[i]);
            if u[i].is_finite() { qp.push_row(r.iter().map(|x| -x), -u[i]); }
        }
        if qp.solve(1e-12) == nullpath::control::qp::QpStatus::Solved { okn += 1; }
    }
    println!("nullpath DenseQp cold: {:.1} us/solve ({} solved)", t.elapsed().as_secs_f64()*1e6/probs.len() as f64, okn);
}
