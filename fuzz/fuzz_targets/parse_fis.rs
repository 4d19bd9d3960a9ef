//! Any text: the `.fis` parser returns an engine or an error, never panics; an engine it
//! returns writes out and parses back to the same engine, and evaluates to finite outputs.
#![no_main]

use fuzzy_core::fis::{Fis, FisReal};
use fuzzy_core::{DefaultMath, Math};
use libfuzzer_sys::fuzz_target;

fn check<T: FisReal>(text: &str)
where
    DefaultMath: Math<T>,
{
    let Ok(fis) = Fis::<T, 4, 2, 8, 16>::parse(text) else { return };
    let written = fis.to_string();
    let again = Fis::<T, 4, 2, 8, 16>::parse(&written)
        .unwrap_or_else(|e| panic!("written text does not parse: {e}\n{written}"));
    assert_eq!(fis, again, "round trip changed the engine\n{written}");
    let inputs = fis.inputs();
    for k in 0..3u32 {
        let mut x = [T::ZERO; 4];
        for (xi, v) in x.iter_mut().zip(inputs) {
            let (lo, hi) = v.range();
            *xi = lo + (hi - lo) * T::from_f64(f64::from(k) / 2.0);
        }
        for (o, y) in fis.eval(&x).iter().enumerate().take(fis.n_outputs()) {
            assert!(y.is_finite(), "output {o} not finite at {x:?}\n{written}");
        }
    }
}

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = core::str::from_utf8(data) {
        check::<f64>(text);
        check::<f32>(text);
    }
});
