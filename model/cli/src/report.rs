//! `headneck report --out DIR`: the case study as files - CSV tables, SVG plots in the style of
//! the thesis's Figures 3 and 4, time histories, the ONEEQ comparison - and a self-contained
//! `index.html` (every plot embedded inline, viewable offline) that links them all.

use std::fmt::Write as _;
use std::path::Path;

use nalgebra::SVector;

use super::config::Inputs;
use super::table::{num, Table};
use super::{case_properties, cases_table, statics_table, write, CliError};
use crate::plot::{render_svg, Chart, Series, Style};
use model::analysis::frf::{frequency_response, linear_grid};
use model::analysis::modal::{damping_matrix, Damping};
use model::analysis::simulate::{simulate, BaseMotion, Channel, Record, SimulationOptions};
use model::analysis::spectra::band_limited_noise;
use model::models::{HeadNeck4, ThetaH1};
use model::Model;
use thesis::data::{HelmetCase, TABLE7};
use thesis::helmet_study::{beta_for_frequency, stability_threshold, ModelKind};
use thesis::oneeq::{inputs_for, run as oneeq_run, Entry};
use thesis::units::n_m_to_n_cm;

/// Modal damping used for the consistent frequency responses (the thesis's recommendation).
pub const REPORT_DAMPING: f64 = 0.19;

fn err(e: impl std::fmt::Display) -> CliError {
    CliError(e.to_string())
}

struct Report {
    dir: std::path::PathBuf,
    files: Vec<(String, String)>,
    html: String,
}

impl Report {
    fn file(&mut self, name: &str, what: &str, text: &str) -> Result<(), CliError> {
        write(&self.dir.join(name), text)?;
        self.files.push((name.to_string(), what.to_string()));
        Ok(())
    }

    fn chart(&mut self, name: &str, what: &str, chart: &Chart) -> Result<(), CliError> {
        let svg = render_svg(chart).map_err(|e| CliError(format!("plot `{name}`: {e}")))?;
        self.file(name, what, &svg)?;
        let _ = writeln!(
            self.html,
            "<figure id=\"{name}\">{}<figcaption><a href=\"{name}\">{name}</a>: {what}</figcaption></figure>",
            strip_xml_header(&svg)
        );
        Ok(())
    }

    fn table(&mut self, name: &str, what: &str, t: &Table) -> Result<(), CliError> {
        self.file(name, what, &t.csv())?;
        let _ = write!(
            self.html,
            "<p><a href=\"{name}\">{name}</a>: {what}</p>\n{}\n",
            html_table(t)
        );
        Ok(())
    }

    fn text(&mut self, html: &str) {
        self.html.push_str(html);
        self.html.push('\n');
    }
}

fn strip_xml_header(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn html_table(t: &Table) -> String {
    let mut s = String::from("<table><thead><tr>");
    for h in &t.header {
        let _ = write!(s, "<th>{}</th>", escape(h));
    }
    s.push_str("</tr></thead><tbody>");
    for r in &t.rows {
        s.push_str("<tr>");
        for c in r {
            let _ = write!(s, "<td>{}</td>", escape(c));
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table>");
    s
}

fn normalised(v: &[f64]) -> Vec<f64> {
    let m = v
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0f64, |a, x| a.max(x.abs()));
    if m > 0.0 {
        v.iter().map(|x| x / m).collect()
    } else {
        v.to_vec()
    }
}

fn series(label: &str, x: Vec<f64>, y: Vec<f64>, style: Style) -> Series {
    Series::new(label, x, y).with_style(style)
}

fn chart(title: &str, x_label: &str, y_label: &str, series: Vec<Series>, log_y: bool) -> Chart {
    Chart {
        title: title.to_string(),
        x_label: x_label.to_string(),
        y_label: y_label.to_string(),
        series,
        log_y,
        x_range: None,
        y_range: None,
        width: 820,
        height: 480,
    }
}

/// Writes the report and returns a summary for the terminal.
pub fn write_report(out: &Path, inp: &Inputs, quiet: bool) -> Result<String, CliError> {
    std::fs::create_dir_all(out).map_err(|e| {
        CliError(format!(
            "cannot create the output directory `{}`: {e}",
            out.display()
        ))
    })?;
    // Fail early, before any work, if the directory is not writable.
    write(&out.join(".write-test"), "")?;
    let _ = std::fs::remove_file(out.join(".write-test"));
    let steps = 6 + HelmetCase::ALL.len() as u64;
    let pb = super::progress(quiet, Some(steps), "report");
    let a = &inp.assumptions;
    let mut r = Report {
        dir: out.to_path_buf(),
        files: Vec::new(),
        html: String::new(),
    };
    r.text("<h2>Head and helmet properties</h2><p>Table 5's 50th-percentile aviator with each of Table 6's helmets, combined into one rigid body (parallel-axis theorem; Table 6's inertias are about the ear-canal point and are shifted to the helmet's CG). L_H and theta_H0 are the distance and angle from the A-OC pivot P to the combined CG.</p>");
    r.table(
        "cases.csv",
        "combined head/helmet properties of each case",
        &cases_table(inp)?,
    )?;
    pb.inc(1);
    r.text("<h2>Statics: Table 7</h2><p>The thesis's static condition beta theta_H0 = m_H L_H g sin theta_H0 evaluated in consistent units, next to Table 7's printed static and dynamic values, and the 1-DOF stability threshold m_H g L_H cos theta_H0. The printed static values are not reproduced, and every printed dynamic value is below the threshold: the posture is unstable at Table 7's springs in consistent units.</p>");
    r.table(
        "statics.csv",
        "Table 7 next to the computed static spring constants",
        &statics_table(inp)?,
    )?;
    pb.inc(1);

    // Modal table and per-case frequency responses.
    let mut modes = Table::new(&[
        "case",
        "model",
        "threshold_N_cm",
        "beta_5Hz_N_cm",
        "mode_frequencies_hz",
    ]);
    let grid = linear_grid(0.5, 25.0, 246);
    let x10: Vec<f64> = grid.iter().map(|f| f * 10.0).collect();
    let mut trans_series = Vec::new();
    r.text("<h2>Frequency response to base z acceleration</h2><p>In the style of the thesis's Figures 3 and 4: the imaginary part (and magnitude) of theta_H's response against frequency x 10. 'Thesis model' is ONEEQ.FOR run on the case with Table 7's spring constant (lengths entered in metres, the reading under which its spring term is consistent; the transfer is the FTFREQ-style estimate from its summed time series, shown at its excitation frequencies 1-25 Hz); 'consistent' are the 1-DOF and 4-DOF models in SI units, Jacobian-linearized about the geometric posture with preloaded springs, with beta_thetaH chosen for a 5 Hz head-bobbing mode and 19% modal damping. Each curve is normalised to its own maximum (the thesis's program and the consistent models do not share units).</p>");
    for c in HelmetCase::ALL {
        let p = case_properties(inp, c)?;
        let mut freq_cells = Vec::new();
        // 1-DOF
        let b1 = beta_for_frequency(&p, ModelKind::OneDof, 5.0, a).map_err(err)?;
        let t1 = stability_threshold(&p, ModelKind::OneDof, a).map_err(err)?;
        let params1 = p.theta_h1(b1.beta, a);
        let q01 = SVector::<f64, 1>::new(p.theta_h0);
        let lin1 = ThetaH1::linearize(&params1, &q01);
        let c1 = damping_matrix(
            &lin1.m0,
            &lin1.c0,
            &lin1.k0,
            Damping::Modal {
                ratio: REPORT_DAMPING,
            },
        )
        .map_err(err)?;
        let z1 = ThetaH1::CHANNELS
            .iter()
            .position(|n| *n == "z")
            .unwrap_or(1);
        let h1 = frequency_response(&lin1, &c1, &grid)
            .map_err(err)?
            .series(0, z1);
        modes.push(vec![
            c.name().into(),
            "1-DOF".into(),
            num(n_m_to_n_cm(t1), 1),
            num(n_m_to_n_cm(b1.beta), 1),
            b1.frequencies_hz
                .iter()
                .map(|f| num(*f, 3))
                .collect::<Vec<_>>()
                .join(" "),
        ]);
        // 4-DOF
        let b4 = beta_for_frequency(&p, ModelKind::FourDof, 5.0, a).map_err(err)?;
        let t4 = stability_threshold(&p, ModelKind::FourDof, a).map_err(err)?;
        let params4 = p.head_neck4(b4.beta, a);
        let q04 = p.operating_point();
        let lin4 = HeadNeck4::linearize(&params4, &q04);
        let c4 = damping_matrix(
            &lin4.m0,
            &lin4.c0,
            &lin4.k0,
            Damping::Modal {
                ratio: REPORT_DAMPING,
            },
        )
        .map_err(err)?;
        let z4 = HeadNeck4::CHANNELS
            .iter()
            .position(|n| *n == "z")
            .unwrap_or(2);
        let frf4 = frequency_response(&lin4, &c4, &grid).map_err(err)?;
        let h4 = frf4.series(HeadNeck4::Q_THETA_H, z4);
        freq_cells.extend(b4.frequencies_hz.iter().map(|f| num(*f, 3)));
        modes.push(vec![
            c.name().into(),
            "4-DOF".into(),
            num(n_m_to_n_cm(t4), 1),
            num(n_m_to_n_cm(b4.beta), 1),
            freq_cells.join(" "),
        ]);
        let out4 = HeadNeck4::linearize_outputs(&params4, &q04);
        let hz = HeadNeck4::OUTPUTS
            .iter()
            .position(|n| *n == "head.z")
            .unwrap_or(2);
        let tr: Vec<f64> = frf4
            .transmissibility(&out4)
            .iter()
            .map(|m| m[(hz, z4)].norm())
            .collect();
        trans_series.push(series(c.name(), grid.clone(), tr, Style::Solid));
        // The thesis's program for this case (first Table 7 row of the case).
        let beta7 = TABLE7
            .iter()
            .find(|row| row.case == c)
            .map(|row| row.dynamic_n_cm)
            .unwrap_or(150.0);
        let (_, rows) = oneeq_run(&inputs_for(&p, beta7, Entry::Metres)).map_err(err)?;
        let ox: Vec<f64> = rows
            .iter()
            .filter(|r| r.frequency >= 1.0)
            .map(|r| r.frequency * 10.0)
            .collect();
        let oim: Vec<f64> = rows
            .iter()
            .filter(|r| r.frequency >= 1.0)
            .map(|r| r.transfer.im)
            .collect();
        let omag: Vec<f64> = rows
            .iter()
            .filter(|r| r.frequency >= 1.0)
            .map(|r| r.amplitude)
            .collect();
        let im1: Vec<f64> = h1.iter().map(|v| v.im).collect();
        let im4: Vec<f64> = h4.iter().map(|v| v.im).collect();
        r.chart(
            &format!("imag_{}.svg", c.name()),
            &format!("{} helmet: imaginary part of the theta_H response, thesis's program vs consistent models", c.name()),
            &chart(
                &format!("{} helmet, z excitation: Im(theta_H response), normalised", c.name()),
                "frequency x 10 (Hz x 10)",
                "imaginary part (normalised)",
                vec![
                    series(&format!("thesis model (ONEEQ, beta {beta7} N cm/rad)"), ox.clone(), normalised(&oim), Style::Points),
                    series(&format!("consistent 1-DOF (beta {:.0} N cm/rad, 19%)", n_m_to_n_cm(b1.beta)), x10.clone(), normalised(&im1), Style::Dashed),
                    series(&format!("consistent 4-DOF (beta {:.0} N cm/rad, 19%)", n_m_to_n_cm(b4.beta)), x10.clone(), normalised(&im4), Style::Solid),
                ],
                false,
            ),
        )?;
        let m1: Vec<f64> = h1.iter().map(|v| v.norm()).collect();
        let m4: Vec<f64> = h4.iter().map(|v| v.norm()).collect();
        r.chart(
            &format!("mag_{}.svg", c.name()),
            &format!("{} helmet: magnitude of the theta_H response", c.name()),
            &chart(
                &format!(
                    "{} helmet, z excitation: |theta_H response|, normalised",
                    c.name()
                ),
                "frequency x 10 (Hz x 10)",
                "magnitude (normalised, log scale)",
                vec![
                    series("thesis model (ONEEQ)", ox, normalised(&omag), Style::Points),
                    series(
                        "consistent 1-DOF",
                        x10.clone(),
                        normalised(&m1),
                        Style::Dashed,
                    ),
                    series(
                        "consistent 4-DOF",
                        x10.clone(),
                        normalised(&m4),
                        Style::Solid,
                    ),
                ],
                true,
            ),
        )?;
        pb.inc(1);
    }
    r.text("<h2>Modes</h2><p>Stability threshold and the spring constant for a 5 Hz head-bobbing mode, with the natural frequencies there (geometric operating point, preloaded springs).</p>");
    r.table(
        "modes.csv",
        "stability thresholds, beta for 5 Hz and natural frequencies",
        &modes,
    )?;
    r.text("<h2>Transmissibility</h2><p>Vertical acceleration of the head/helmet CG per unit base z acceleration (4-DOF, beta for 5 Hz, 19% modal damping).</p>");
    r.chart(
        "transmissibility.svg",
        "head CG z acceleration per base z acceleration, all helmets",
        &chart(
            "Head transmissibility, z",
            "frequency (Hz)",
            "|a_head,z / a_base,z|",
            trans_series,
            false,
        ),
    )?;
    pb.inc(1);

    // Lateral (y) excitation with the 6-DOF model.
    r.text("<h2>Lateral excitation: the 6-DOF model with lateral bending</h2><p>HeadNeck6 adds lateral bending (a rotation about x) at both pivots, the thesis's Section V recommendation; each segment is oriented by Rz(phi) Ry(theta) Rx(psi) with the exact angular velocity and full inertia tensors, the lateral springs equal to the flexion springs (isotropic joints, for lack of data), beta_thetaH for a 5 Hz head-bobbing mode. The side-loaded (IHADSS) helmet leans the head to the left at rest (psi_H0 < 0), which couples lateral and sagittal motion.</p>");
    let mut lateral = Table::new(&["case", "beta_5Hz_N_cm", "psi_H0_deg", "mode_frequencies_hz"]);
    let mut lat_series = Vec::new();
    let mut lat_trans = Vec::new();
    for c in HelmetCase::ALL {
        let p = case_properties(inp, c)?;
        let b6 = beta_for_frequency(&p, ModelKind::SixDof, 5.0, a).map_err(err)?;
        let q06 = p.operating_point6();
        lateral.push(vec![
            c.name().into(),
            num(n_m_to_n_cm(b6.beta), 1),
            num(q06[5].to_degrees(), 2),
            b6.frequencies_hz
                .iter()
                .map(|f| num(*f, 3))
                .collect::<Vec<_>>()
                .join(" "),
        ]);
        {
            let params6 = p.head_neck6(b6.beta, a);
            let lin6 = model::models::HeadNeck6::linearize(&params6, &q06);
            let c6 = damping_matrix(
                &lin6.m0,
                &lin6.c0,
                &lin6.k0,
                Damping::Modal {
                    ratio: REPORT_DAMPING,
                },
            )
            .map_err(err)?;
            let y = model::models::HeadNeck6::CHANNELS
                .iter()
                .position(|n| *n == "y")
                .unwrap_or(1);
            let frf6 = frequency_response(&lin6, &c6, &grid).map_err(err)?;
            let psi: Vec<f64> = frf6
                .series(model::models::HeadNeck6::Q_PSI_H, y)
                .iter()
                .map(|v| v.norm())
                .collect();
            lat_series.push(series(
                &format!("{} helmet: |psi_H / y''|", c.name()),
                grid.clone(),
                psi,
                if c == HelmetCase::Side {
                    Style::Solid
                } else {
                    Style::Dashed
                },
            ));
            let out6 = model::models::HeadNeck6::linearize_outputs(&params6, &q06);
            let hy = model::models::HeadNeck6::OUTPUTS
                .iter()
                .position(|n| *n == "head.y")
                .unwrap_or(1);
            let tr: Vec<f64> = frf6
                .transmissibility(&out6)
                .iter()
                .map(|m| m[(hy, y)].norm())
                .collect();
            lat_trans.push(series(
                &format!("{} helmet", c.name()),
                grid.clone(),
                tr,
                if c == HelmetCase::Side {
                    Style::Solid
                } else {
                    Style::Dashed
                },
            ));
        }
    }
    r.table(
        "lateral_modes.csv",
        "6-DOF natural frequencies of every helmet (beta for 5 Hz head bobbing)",
        &lateral,
    )?;
    r.chart(
        "lateral_frf.svg",
        "lateral bending response to base y acceleration, all helmets, the side-loaded one solid (6-DOF, 19% damping)",
        &chart("Lateral excitation: head lateral bending", "frequency (Hz)", "|psi_H / y''| (rad per m/s^2, log scale)", lat_series, true),
    )?;
    r.chart(
        "lateral_transmissibility.svg",
        "head CG y acceleration per base y acceleration, all helmets, the side-loaded one solid (6-DOF)",
        &chart(
            "Lateral head transmissibility",
            "frequency (Hz)",
            "|a_head,y / a_base,y|",
            lat_trans,
            false,
        ),
    )?;
    pb.inc(1);

    // Time histories: nonlinear 4-DOF, center helmet, beta for 5 Hz.
    let p = case_properties(inp, HelmetCase::Center)?;
    let beta = beta_for_frequency(&p, ModelKind::FourDof, 5.0, a)
        .map_err(err)?
        .beta;
    let params = p.head_neck4(beta, a);
    // HeadNeck4's springs have zero neutral angle: the run starts at rest in its static
    // equilibrium (Newton from the geometric posture), where the base motion is the only input.
    let q0 = model::analysis::statics::static_equilibrium::<HeadNeck4, 4, 3, 6>(
        &params,
        p.operating_point(),
    )
    .map_err(err)?
    .q;
    let opts = SimulationOptions {
        t_end: 4.0,
        output_step: 0.002,
        ..SimulationOptions::default()
    };
    let sine = BaseMotion {
        channels: [
            Channel::sine_acceleration(0.5 * 9.80665, 3.0, 0.0).map_err(err)?,
            Channel::Zero,
            Channel::Zero,
        ],
    };
    let traj =
        simulate::<HeadNeck4, 4, 3, 6>(&params, q0, SVector::zeros(), &sine, &opts).map_err(err)?;
    let t: Vec<f64> = traj.time.clone();
    let th: Vec<f64> = traj
        .q
        .iter()
        .map(|q| q[HeadNeck4::Q_THETA_H] - q0[HeadNeck4::Q_THETA_H])
        .collect();
    let tn: Vec<f64> = traj
        .q
        .iter()
        .map(|q| q[HeadNeck4::Q_THETA_N] - q0[HeadNeck4::Q_THETA_N])
        .collect();
    r.text("<h2>Time histories (nonlinear 4-DOF, center helmet, undamped)</h2><p>The full nonlinear equations under a 0.5 g, 3 Hz fore-aft (x) base sine and under band-limited random fore-aft base acceleration (0.5-20 Hz, 1 m/s^2 rms), from rest in the static equilibrium of the thesis's zero-neutral springs (found by Newton's method). With those springs the equilibrium is the upright posture, where vertical (z) base motion does not excite flexion at all (z enters through sin theta), so the time histories use x. The model has no damping, so free vibration at the natural frequencies persists.</p>");
    r.chart(
        "time_sine.svg",
        "nonlinear response to a 0.5 g, 3 Hz base x sine",
        &chart(
            "Center helmet, 0.5 g 3 Hz x sine",
            "time (s)",
            "deviation from equilibrium (rad)",
            vec![
                series("theta_H - theta_H,eq", t.clone(), th, Style::Solid),
                series("theta_N - theta_N,eq", t.clone(), tn, Style::Dashed),
            ],
            false,
        ),
    )?;
    pb.inc(1);
    let fs = 500.0;
    let acc = band_limited_noise(2001, fs, 0.5, 20.0, 1.0, 1988).map_err(err)?;
    let random = BaseMotion {
        channels: [
            Channel::Record(Record::uniform(0.0, 1.0 / fs, acc).map_err(err)?),
            Channel::Zero,
            Channel::Zero,
        ],
    };
    let traj = simulate::<HeadNeck4, 4, 3, 6>(&params, q0, SVector::zeros(), &random, &opts)
        .map_err(err)?;
    let th: Vec<f64> = traj
        .q
        .iter()
        .map(|q| q[HeadNeck4::Q_THETA_H] - q0[HeadNeck4::Q_THETA_H])
        .collect();
    let ax: Vec<f64> = traj.outputs.iter().map(|o| o.acceleration[0]).collect();
    r.chart(
        "time_random.svg",
        "nonlinear response to band-limited random base x acceleration",
        &chart(
            "Center helmet, random x (1 m/s^2 rms, 0.5-20 Hz)",
            "time (s)",
            "deviation from equilibrium (rad)",
            vec![series(
                "theta_H - theta_H,eq",
                traj.time.clone(),
                th,
                Style::Solid,
            )],
            false,
        ),
    )?;
    let mut hist = Table::new(&["time_s", "theta_h_deviation_rad", "head_ax_m_s2"]);
    for k in 0..traj.len() {
        hist.push(vec![
            num(traj.time[k], 3),
            format!(
                "{:.6e}",
                traj.q[k][HeadNeck4::Q_THETA_H] - q0[HeadNeck4::Q_THETA_H]
            ),
            format!("{:.6e}", ax[k]),
        ]);
    }
    r.file("time_random.csv", "random-run time history", &hist.csv())?;
    pb.inc(1);

    // ONEEQ comparison.
    r.text("<h2>ONEEQ.FOR and the consistent analysis</h2><p>The thesis's program reproduced as listed (its unit mix included). Its response RESPN = C2/DENOM is singular wherever its time-varying denominator crosses zero. Entered as prompted (cm, kg cm^2) it never does; entered in metres it does for every excitation frequency below about 5 Hz - the edge that most plausibly produced the thesis's 'peak near 5 Hz'. The largest |RESPN| per excitation frequency shows it.</p>");
    let mut oneeq_series = Vec::new();
    let mut ot = Table::new(&[
        "case",
        "treatment",
        "BTHETH_N_cm",
        "entry",
        "denominator_sign_change_up_to_hz",
    ]);
    for row in TABLE7 {
        let p = case_properties(inp, row.case)?;
        for (entry, label) in [
            (Entry::AsPrompted, "as prompted"),
            (Entry::Metres, "metres"),
        ] {
            let (time, _) = oneeq_run(&inputs_for(&p, row.dynamic_n_cm, entry)).map_err(err)?;
            let last = time
                .frequencies
                .iter()
                .zip(&time.denominator_changes_sign)
                .filter(|x| *x.1)
                .map(|x| *x.0)
                .fold(f64::NAN, f64::max);
            ot.push(vec![
                row.case.name().into(),
                row.treatment.into(),
                num(row.dynamic_n_cm, 1),
                label.into(),
                if last.is_finite() {
                    num(last, 1)
                } else {
                    "never".into()
                },
            ]);
            if entry == Entry::Metres && row.treatment == "center of gravity effects" {
                oneeq_series.push(series(
                    &format!("{} (BTHETH {})", row.case.name(), row.dynamic_n_cm),
                    time.frequencies.clone(),
                    time.max_response.clone(),
                    Style::Solid,
                ));
            }
        }
    }
    r.table(
        "oneeq.csv",
        "where ONEEQ's denominator changes sign, per Table 7 row",
        &ot,
    )?;
    r.chart(
        "oneeq.svg",
        "ONEEQ's largest |RESPN| per excitation frequency (entered in metres)",
        &chart(
            "ONEEQ.FOR: largest |RESPN| per excitation frequency",
            "excitation frequency (Hz)",
            "max |RESPN| (log scale)",
            oneeq_series,
            true,
        ),
    )?;
    pb.inc(1);
    pb.finish_and_clear();

    let mut index = String::from("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>headneck report</title><style>body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.4}table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}th{background:#eee}figure{margin:1.5em 0}svg{max-width:100%;height:auto}</style></head><body>");
    let _ = write!(
        index,
        "<h1>Head-neck-helmet vibration: the case study of Hayes (1988), recomputed</h1>\
         <p>Generated by <code>headneck report</code>. Equations derived from the model's energies at compile time (see the equations and errata in the repository's docs). Assumptions for what the thesis leaves open: ear-canal point ({:.1}, {:.1}, {:.1}) cm in Table 5's frame; neck inertia from Table 5: {}; beta_thetaN = {} N m/rad, beta_phiN = {} N m/rad, beta_phiH = {} N m/rad; g = {} m/s^2.</p>",
        a.ear_canal_cm[0], a.ear_canal_cm[1], a.ear_canal_cm[2], a.neck_inertia, a.beta_theta_n, a.beta_phi_n, a.beta_phi_h, a.gravity
    );
    index.push_str("<h2>Files</h2><ul>");
    for (f, what) in &r.files {
        let _ = write!(index, "<li><a href=\"{f}\">{f}</a>: {}</li>", escape(what));
    }
    index.push_str("</ul>");
    index.push_str(&r.html);
    index.push_str("</body></html>\n");
    write(&out.join("index.html"), &index)?;
    Ok(format!(
        "report written to {} ({} files and index.html)\n",
        out.display(),
        r.files.len()
    ))
}
