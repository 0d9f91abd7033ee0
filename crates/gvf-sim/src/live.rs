//! The live view: a run served over the Foxglove WebSocket protocol (subprotocol `foxglove.sdk.v1`,
//! the SDK's `WebSocketServer`), on the same channels as the log, paced at a multiple of real
//! time, for the Foxglove app's "Open connection → Foxglove WebSocket". Needs gvf-sim's `live`
//! feature (it brings tokio and tungstenite).
//!
//! The server advertises the channels, then waits for a client to subscribe before the run
//! starts, so the viewer sees it from `t = 0`. It announces the simulated time (capability
//! `time`) before each sample. The MCAP log is recorded from the same messages: it is the same
//! bytes as [`log::mcap_bytes`](crate::log::mcap_bytes), whatever the clients do: a client that
//! reads slowly loses messages (the server's queues drop the oldest) or is dropped, and one that
//! never reads is cut off when the server stops, so that [`serve`] returns at most `DRAIN` +
//! `CLOSE` (0.8 s) after the last sample. [`LiveStream`] serves a run as it goes
//! instead (the Python stepper), a sample at a time.

use std::sync::{Arc, Condvar, Mutex, PoisonError};
use std::time::{Duration, Instant};

use foxglove::websocket::{Capability, ChannelView, Client, ServerListener};
use foxglove::{Context, FoxgloveError, WebSocketServerHandle};

use crate::log::{Channels, LogState, nanos, record};
use crate::run::RunResult;
use crate::sample::Sample;
use crate::scenario::Scenario;

/// The address the live view listens on (loopback only).
pub const HOST: &str = "127.0.0.1";

/// After the first subscription, how long the client has to subscribe to its other channels
/// before the run starts.
const SETTLE: Duration = Duration::from_millis(300);

/// After the last sample, how long queued messages have to reach the clients before the server
/// closes.
const DRAIN: Duration = Duration::from_millis(500);

/// How long the server's clients have to close once it stops; a client that has not (one that
/// stopped reading: its socket is full) is cut off. [`DRAIN`] and this keep the end of a run
/// within a second of its last sample, whatever the clients do.
const CLOSE: Duration = Duration::from_millis(300);

/// How to serve a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiveOptions {
    /// TCP port on [`HOST`]; 0 lets the system choose (see `on_listening`).
    pub port: u16,
    /// Simulated seconds per wall-clock second; 0 is as fast as possible.
    pub speed: f64,
}

/// Raised once a client subscribes to any channel.
#[derive(Default)]
struct Subscribed {
    yes: Mutex<bool>,
    changed: Condvar,
}

impl ServerListener for Subscribed {
    fn on_subscribe(&self, _client: Client, _channel: ChannelView) {
        *self.yes.lock().unwrap_or_else(PoisonError::into_inner) = true;
        self.changed.notify_all();
    }
}

impl Subscribed {
    /// Waits until a client subscribes, at most `timeout` (`None`: for ever, a wait whose
    /// deadline is past any clock's); whether one did.
    fn wait(&self, timeout: Option<Duration>) -> bool {
        let yes = self.yes.lock().unwrap_or_else(PoisonError::into_inner);
        let timeout = timeout.unwrap_or(Duration::MAX);
        let waited = self.changed.wait_timeout_while(yes, timeout, |yes| !*yes);
        *waited.unwrap_or_else(PoisonError::into_inner).0
    }
}

/// Serves `result` (a run of `scenario`) live and returns its MCAP log. `on_listening(port)` is
/// called once the server listens, before waiting for a client.
pub fn serve(
    scenario: &Scenario,
    result: &RunResult,
    options: LiveOptions,
    on_listening: impl FnOnce(u16),
) -> Result<Vec<u8>, FoxgloveError> {
    let mut live = LiveStream::start(scenario, options.port)?;
    on_listening(live.port());
    live.wait_for_client(None);
    let server = live.server.take().expect("started");
    let start = Instant::now();
    let bytes = record(&live.ctx, &live.channels, scenario, result, |ns| {
        if options.speed > 0.0 {
            let due = Duration::try_from_secs_f64(ns as f64 * 1e-9 / options.speed);
            if let Some(wait) = due.ok().and_then(|d| d.checked_sub(start.elapsed())) {
                std::thread::sleep(wait);
            }
        }
        server.broadcast_time(ns);
    });
    std::thread::sleep(DRAIN);
    stop_within(server, CLOSE);
    bytes
}

/// Stops `server`, waiting at most `bound` for its clients to close: the wait is dropped after
/// it, and with it the server's tasks (a client that stopped reading would hold a graceful
/// shutdown for ever).
fn stop_within(server: WebSocketServerHandle, bound: Duration) {
    let shutdown = server.stop();
    let waited = tokio::runtime::Builder::new_current_thread()
        .enable_time()
        .build()
        // The timer is made inside the runtime, which it needs.
        .map(|rt| rt.block_on(async { tokio::time::timeout(bound, shutdown.wait()).await }));
    // No runtime for the timer (out of threads): `shutdown` was dropped unwaited, which cuts
    // every client off at once.
    drop(waited);
}

/// The live view of a run on the log's channels: [`serve`] records a finished run through it;
/// the Python stepper sends each sample as it is recorded. Dropping it stops the server.
pub struct LiveStream {
    /// The channels' context (the server is one of its sinks, an MCAP writer may be another).
    ctx: Arc<Context>,
    channels: Channels,
    server: Option<WebSocketServerHandle>,
    subscribed: Arc<Subscribed>,
    state: LogState,
    sent: usize,
}

impl LiveStream {
    /// Serves the channels of `scenario` on [`HOST`]:`port` (0: any free port).
    pub fn start(scenario: &Scenario, port: u16) -> Result<Self, FoxgloveError> {
        let ctx = Context::new();
        let subscribed = Arc::new(Subscribed::default());
        let server = ctx
            .websocket_server()
            .name(format!("gvf {}", scenario.name()))
            .bind(HOST, port)
            .capabilities([Capability::Time])
            .listener(subscribed.clone())
            .start_blocking()?;
        Ok(Self {
            channels: Channels::new(&ctx, scenario),
            ctx,
            server: Some(server),
            subscribed,
            state: LogState::new(scenario),
            sent: 0,
        })
    }

    /// The TCP port it listens on.
    pub fn port(&self) -> u16 {
        self.server.as_ref().map_or(0, WebSocketServerHandle::port)
    }

    /// Waits at most `timeout` (`None`: for ever) until a client subscribes, then a moment for
    /// its other subscriptions; whether one did.
    pub fn wait_for_client(&self, timeout: Option<Duration>) -> bool {
        let yes = self.subscribed.wait(timeout);
        if yes {
            std::thread::sleep(SETTLE);
        }
        yes
    }

    /// Sends the samples of `samples` (one vehicle's, recorded so far) not sent yet, with the
    /// simulated time. Fewer samples than were sent is a new run (after a reset): it starts over.
    pub fn send(&mut self, scenario: &Scenario, samples: &[Sample]) {
        if samples.len() < self.sent {
            self.sent = 0;
            self.state = LogState::new(scenario);
        }
        for k in self.sent..samples.len() {
            if let Some(server) = &self.server {
                server.broadcast_time(nanos(samples[k].t));
            }
            self.channels
                .log_sample(scenario, &[samples], k, false, &mut self.state);
        }
        self.sent = samples.len();
    }
}

impl Drop for LiveStream {
    fn drop(&mut self) {
        if let Some(server) = self.server.take() {
            drop(server.stop());
        }
    }
}
