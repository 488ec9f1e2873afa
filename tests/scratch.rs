mod common;
use projcap::*;
#[test]
fn scratch() {
    let rows = common::area_table();
    for prec in 0..2 {
        let mut worst = (0.0, 0.0, 0.0);
        for r in &rows {
            let f = if prec == 0 {
                Cap::<f32>::from_angles(r.alpha as f32, r.beta as f32).unwrap().projected_solid_angle() as f64
            } else {
                match Cap::<f64>::from_angles(r.alpha, r.beta) { Ok(c) => c.projected_solid_angle(), Err(_) => { assert!(r.alpha > std::f64::consts::FRAC_PI_2 || r.beta.abs() > std::f64::consts::FRAC_PI_2); continue } }
            };
            let e = if r.area == 0.0 { f.abs() } else { (f / r.area - 1.0).abs() };
            if e > 1e-6 && prec == 0 || e > 1e-13 && prec == 1 { println!("{prec} a={} b={} F={} truth={} e={e:e} {:?}", r.alpha, r.beta, f, r.area, Cap::<f64>::from_angles(r.alpha.min(std::f64::consts::FRAC_PI_2), r.beta.clamp(-1.5707963267948966,1.5707963267948966)).unwrap().lune_method()); }
            if e > worst.0 { worst = (e, r.alpha, r.beta); }
        }
        println!("prec {prec}: worst {:?}", worst);
    }
}

fn errs<T: Scalar>(r: &common::SampleRow) -> Option<(f64, f64, f64, u32)> {
    let cap = Cap::<T>::from_angles(T::from_f64(r.alpha), T::from_f64(r.beta)).ok()?;
    let u = [T::from_f64(r.s), T::from_f64(r.t)];
    let smp = if r.map == "parallel" { ParallelMap::new(cap).sample(u)? } else { RadialMap::new(cap).sample(u)? };
    let d = common::to_f64(smp.direction);
    let (ds, dt) = r.st_error(d);
    let dz = ((d[2] - r.dir[2]) / r.dir[2]).abs();
    Some((ds, dt, dz, smp.iterations))
}

#[test]
fn scratch_samples() {
    let rows = common::sample_table();
    for map in ["parallel", "radial"] {
        for prec in 0..2 {
            let mut w = [(0.0f64, 0.0, 0.0); 3];
            let mut its = 0u32; let mut tot = 0u64; let mut n = 0u64;
            for r in rows.iter().filter(|r| r.map == map) {
                let e = if prec == 0 { errs::<f32>(r) } else { errs::<f64>(r) };
                let Some((ds, dt, dz, it)) = e else { continue };
                its = its.max(it); tot += it as u64; n += 1;
                for (k, v) in [ds, dt, dz].into_iter().enumerate() {
                    if v > w[k].0 { w[k] = (v, r.alpha, r.beta); }
                }
            }
            println!("{map} prec {prec}: ds {:?} dt {:?} dz {:?} max it {its} mean {}", w[0], w[1], w[2], tot as f64 / n as f64);
        }
    }
}
#[test]
fn dbg_radial() {
    let cap = Cap::<f64>::from_angles(0.004650000017136335, -0.0020000000949949026).unwrap();
    let m = RadialMap::new(cap);
    println!("{:?}", cap);
    for t in [0.03, 0.3, 0.5, 0.62, 0.9, 0.995] {
        let s = m.sample([0.05, t]).unwrap();
        println!("t={t} {:?} inv {:?}", s, m.invert(s.direction));
    }
    for k in 0..=10 { let th = 0.5 * k as f64 / 10.0; println!("th {th} A {}", m.partial_area(th)); }
}
#[test]
fn dbg_radial2() {
    let (a, b) = (0.004650000017136335f64, -4.649999937100802e-6f64);
    let c32 = Cap::<f32>::from_angles(a as f32, b as f32).unwrap();
    let c64 = Cap::<f64>::from_angles(a, b).unwrap();
    println!("{:?}\n{:?}", c32, c64);
    let (m32, m64) = (RadialMap::new(c32), RadialMap::new(c64));
    for t in [0.03f64, 0.3, 0.62, 0.9, 0.995] {
        for s in [0.05, 0.95] {
        let s32 = m32.sample([s as f32, t as f32]).unwrap();
        let s64 = m64.sample([s, t]).unwrap();
        println!("t={t} s={s}\n {:?}\n {:?}", s32.direction, s64.direction);
        }
    }
    for k in 0..=10 { let th = 1.5707 * k as f64 / 10.0; println!("th {th} A32 {} A64 {}", m32.partial_area(th as f32), m64.partial_area(th)); }
}
