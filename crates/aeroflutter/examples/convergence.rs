//! Convergence of the eigen flutter speed in the element count and in the
//! time step separately, for both load schemes, against Theodorsen's:
//!
//! ```text
//! cargo run --release -p aeroflutter --example convergence [FREQUENCY_RATIO...]
//! ```
//!
//! Each row is an element count, each column a time step in element units
//! (`aero.time_step`; the physical step is `time_step / elements` chords of
//! travel), each entry the flutter speed's relative error in percent.

use aeroflutter::Case;
use aeroflutter::aero::lattice::LoadScheme;
use aeroflutter::linear::stability::flutter_from;
use aeroflutter::linear::{LinearOptions, eigen_flutter};

fn main() {
    let ratios: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let ratios = if ratios.is_empty() {
        vec![0.6, 1.2, 1.5]
    } else {
        ratios
    };
    let options = LinearOptions::default();
    let steps = [2.0, 1.0, 0.5];
    for wbar in ratios {
        let mut case = Case::table1();
        case.section.frequency_ratio = wbar;
        let Some(theodorsen) = aeroflutter::theory::flutter::vg_flutter(&case.section) else {
            println!("frequency ratio {wbar}: no classical flutter");
            continue;
        };
        let v_t = theodorsen.reduced_velocity;
        for scheme in [LoadScheme::Paper, LoadScheme::SecondOrder] {
            println!(
                "frequency ratio {wbar}, k_F = {:.3}, Theodorsen V_F = {v_t:.5}, {scheme:?}: error of V_F in %",
                theodorsen.reduced_frequency
            );
            println!("  elements   dtau = {:?}", steps);
            let mut c = case.clone();
            c.aero.load_scheme = scheme;
            let Ok(mut near) = eigen_flutter(&c, &options) else {
                println!("  no flutter found");
                continue;
            };
            for n in [20usize, 40, 80, 160, 320] {
                let mut row = format!("  {n:>8}  ");
                let mut guess = near;
                for (i, &dt) in steps.iter().enumerate() {
                    let mut cc = c.clone();
                    cc.aero.elements = n;
                    cc.aero.time_step = dt;
                    match flutter_from(&cc, &options, &guess) {
                        Ok(f) => {
                            row += &format!(" {:+9.4}", 100.0 * (f.flutter_speed / v_t - 1.0));
                            guess = f;
                            if i == 1 {
                                near = f;
                            }
                        }
                        Err(_) => row += "         -",
                    }
                }
                println!("{row}");
            }
        }
    }
}
