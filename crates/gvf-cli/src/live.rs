//! `gvf-cli run --live`: the run served over the Foxglove WebSocket protocol while its log is
//! recorded (gvf-sim's `live` module; this crate's `live` feature).

/// Parses `--speed`: 0 (as fast as possible) or between 0.001 and 10⁶ simulated seconds per
/// wall-clock second.
pub(crate) fn speed(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(v) if v == 0.0 || (1e-3..=1e6).contains(&v) => Ok(v),
        _ => Err("must be 0 (as fast as possible) or between 0.001 and 1e6".to_string()),
    }
}

/// Serves the run and returns its MCAP log (the same bytes as without `--live`); an error when
/// this build has no live view.
pub(crate) fn log_bytes(
    scenario: &gvf_sim::Scenario,
    result: &gvf_sim::RunResult,
    speed: f64,
    port: u16,
) -> Result<Vec<u8>, String> {
    #[cfg(feature = "live")]
    {
        let options = gvf_sim::live::LiveOptions { port, speed };
        gvf_sim::live::serve(scenario, result, options, |port| {
            crate::say(format_args!(
                "live: ws://{}:{port} (Foxglove app: Open connection, Foxglove WebSocket); the run starts when a client subscribes",
                gvf_sim::live::HOST
            ));
        })
        .map_err(|e| format!("live view: {e}"))
    }
    #[cfg(not(feature = "live"))]
    {
        let _ = (scenario, result, speed, port); // read only by the live view
        Err("--live: this gvf-cli was built without the `live` feature".to_string())
    }
}
