use fuzzy_core::{Mamdani, Max, Min, NoMath, Q16, Defuzz, Options};
use fuzzydrive::controllers::SEED;
#[test]
fn scratch() {
    let f = SEED.with_options(Options{defuzz: Defuzz::Centroid{points:101}, ..SEED.options()}).unwrap();
    let q = Mamdani::<Q16, 2, 2, 3, 9, Min, Max, Min, Max, NoMath>::try_quantize(&f).unwrap();
    let mut n = 0; let g=121;
    for i in 0..=g { for j in 0..=g {
        let (a0,a1) = SEED.inputs()[0].range(); let (d0,d1) = SEED.inputs()[1].range();
        let ma = 0.1*(a1-a0); let md = 0.1*(d1-d0);
        let a = Q16::from_f64(a0-ma + (a1-a0+2.0*ma)*i as f64/g as f64);
        let d = Q16::from_f64(d0-md + (d1-d0+2.0*md)*j as f64/g as f64);
        let yq = q.infer(&[a,d]); let yf = f.infer(&[a.to_f64(), d.to_f64()]);
        for o in 0..2 { if (yq.outputs[o].to_f64()-yf.outputs[o]).abs() > 1e-2 && n < 10 { n+=1;
            println!("{a} {d} o{o}: q {} {:?} f {} {:?} {:?} {:?}", yq.outputs[o], yq.status, yf.outputs[o], yf.status, yq.strengths, yf.strengths); } }
    }}
}
