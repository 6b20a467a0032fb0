//! A small WebDriver client for the browser tests: Debian's `chromedriver` started on a free
//! port, one headless Chromium session, and the W3C commands the tests use, spoken as JSON over
//! HTTP/1.1 on loopback.

use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

/// A running chromedriver and its one session.
pub struct Browser {
    driver: Child,
    port: u16,
    session: String,
    _profile: PathBuf,
}

/// The first of `candidates` that is a file, or a name found on the PATH.
fn find(env: &str, candidates: &[&str]) -> Option<PathBuf> {
    if let Some(p) = std::env::var_os(env) {
        return Some(PathBuf::from(p));
    }
    for c in candidates {
        let p = Path::new(c);
        if p.is_absolute() && p.is_file() {
            return Some(p.to_path_buf());
        }
        if let Some(paths) = std::env::var_os("PATH") {
            for dir in std::env::split_paths(&paths) {
                let full = dir.join(c);
                if full.is_file() {
                    return Some(full);
                }
            }
        }
    }
    None
}

/// Chromium and its driver, when this machine has them (`CHROMIUM`, `CHROMEDRIVER` override).
pub fn available() -> Option<(PathBuf, PathBuf)> {
    let chromium = find(
        "CHROMIUM",
        &["/usr/bin/chromium", "chromium", "chromium-browser"],
    )?;
    let driver = find("CHROMEDRIVER", &["/usr/bin/chromedriver", "chromedriver"])?;
    Some((chromium, driver))
}

/// One HTTP exchange with the driver: the response's JSON body.
fn http(port: u16, method: &str, path: &str, body: Option<&Value>) -> Result<Value, String> {
    let mut stream = TcpStream::connect(("127.0.0.1", port)).map_err(|e| e.to_string())?;
    stream
        .set_read_timeout(Some(Duration::from_secs(60)))
        .map_err(|e| e.to_string())?;
    let body = body.map(Value::to_string).unwrap_or_default();
    let request = format!(
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    );
    stream
        .write_all(request.as_bytes())
        .map_err(|e| e.to_string())?;
    // The head, then the body: by its length, or chunk by chunk (the driver may keep the
    // connection open, so the end of the stream cannot be waited for).
    let mut raw = Vec::new();
    let mut byte = [0u8; 4096];
    let head_end = loop {
        if let Some(k) = raw.windows(4).position(|w| w == b"\r\n\r\n") {
            break k + 4;
        }
        let n = stream.read(&mut byte).map_err(|e| e.to_string())?;
        if n == 0 {
            return Err(format!(
                "the driver closed the connection: {}",
                String::from_utf8_lossy(&raw)
            ));
        }
        raw.extend_from_slice(&byte[..n]);
    };
    let head = String::from_utf8_lossy(&raw[..head_end]).to_ascii_lowercase();
    let length = head
        .lines()
        .find_map(|l| l.strip_prefix("content-length:"))
        .and_then(|v| v.trim().parse::<usize>().ok());
    let chunked = head.contains("transfer-encoding: chunked");
    loop {
        let body = &raw[head_end..];
        let done = match length {
            Some(n) => body.len() >= n,
            None if chunked => body.windows(5).any(|w| w == b"0\r\n\r\n"),
            None => false,
        };
        if done {
            break;
        }
        let n = stream.read(&mut byte).map_err(|e| e.to_string())?;
        if n == 0 {
            break;
        }
        raw.extend_from_slice(&byte[..n]);
    }
    let rest = String::from_utf8_lossy(&raw[head_end..]).into_owned();
    let payload = if chunked { dechunk(&rest) } else { rest };
    let v: Value = serde_json::from_str(&payload).map_err(|e| format!("{e}: {payload}"))?;
    if let Some(error) = v.get("value").and_then(|v| v.get("error")) {
        return Err(format!(
            "{method} {path}: {error}: {}",
            v["value"]["message"]
        ));
    }
    Ok(v)
}

fn dechunk(mut rest: &str) -> String {
    let mut out = String::new();
    while let Some((size, tail)) = rest.split_once("\r\n") {
        let n = usize::from_str_radix(size.trim(), 16).unwrap_or(0);
        if n == 0 || tail.len() < n {
            break;
        }
        out.push_str(&tail[..n]);
        rest = tail[n..].trim_start_matches("\r\n");
    }
    out
}

/// Standard base64, as the driver sends screenshots.
fn base64(text: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => Some(c - b'A'),
        b'a'..=b'z' => Some(c - b'a' + 26),
        b'0'..=b'9' => Some(c - b'0' + 52),
        b'+' => Some(62),
        b'/' => Some(63),
        _ => None,
    };
    let digits: Vec<u8> = text.bytes().filter_map(value).collect();
    let mut out = Vec::with_capacity(digits.len() * 3 / 4);
    for chunk in digits.chunks(4) {
        let mut n = 0u32;
        for (k, d) in chunk.iter().enumerate() {
            n |= u32::from(*d) << (18 - 6 * k);
        }
        let bytes = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&bytes[..chunk.len().saturating_sub(1)]);
    }
    out
}

impl Browser {
    /// A headless Chromium of `size` pixels, or None (with the reason) when it cannot start.
    pub fn start(size: (u32, u32)) -> Result<Browser, String> {
        let (chromium, driver) = available().ok_or("no chromium and chromedriver")?;
        let port = TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map_err(|e| e.to_string())?
            .port();
        let child = Command::new(&driver)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("{}: {e}", driver.display()))?;
        let profile = std::env::temp_dir().join(format!("decomp-chromium-{port}"));
        let _ = std::fs::remove_dir_all(&profile);
        let mut browser = Browser {
            driver: child,
            port,
            session: String::new(),
            _profile: profile.clone(),
        };
        let started = Instant::now();
        while http(port, "GET", "/status", None).is_err() {
            if started.elapsed() > Duration::from_secs(20) {
                return Err("chromedriver did not answer within 20 s".into());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let caps = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:loggingPrefs": {"browser": "ALL"},
            "goog:chromeOptions": {
                "binary": chromium.display().to_string(),
                "args": [
                    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                    "--no-first-run", "--disable-background-networking",
                    "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
                    format!("--user-data-dir={}", profile.display()),
                    format!("--window-size={},{}", size.0, size.1),
                ]
            }
        }}});
        let v = http(port, "POST", "/session", Some(&caps))?;
        browser.session = v["value"]["sessionId"]
            .as_str()
            .ok_or_else(|| format!("no session: {v}"))?
            .to_string();
        Ok(browser)
    }

    fn at(&self, path: &str) -> String {
        format!("/session/{}{path}", self.session)
    }

    /// Opens `url`.
    pub fn open(&self, url: &str) -> Result<(), String> {
        http(
            self.port,
            "POST",
            &self.at("/url"),
            Some(&json!({ "url": url })),
        )
        .map(|_| ())
    }

    /// Runs `script` (a function body) in the page and returns its value.
    pub fn run(&self, script: &str) -> Result<Value, String> {
        let body = json!({ "script": script, "args": [] });
        http(self.port, "POST", &self.at("/execute/sync"), Some(&body)).map(|v| v["value"].clone())
    }

    /// The WebDriver id of the first element matching `css`.
    pub fn element(&self, css: &str) -> Result<String, String> {
        let body = json!({ "using": "css selector", "value": css });
        let v = http(self.port, "POST", &self.at("/element"), Some(&body))?;
        v["value"]
            .as_object()
            .and_then(|o| o.values().next())
            .and_then(Value::as_str)
            .map(str::to_string)
            .ok_or_else(|| format!("no element {css}: {v}"))
    }

    /// Clicks the first element matching `css`, as a pointer would.
    pub fn click(&self, css: &str) -> Result<(), String> {
        let id = self.element(css)?;
        http(
            self.port,
            "POST",
            &self.at(&format!("/element/{id}/click")),
            Some(&json!({})),
        )
        .map(|_| ())
    }

    /// Types `keys` into the first element matching `css` (WebDriver key codes allowed).
    pub fn keys(&self, css: &str, keys: &str) -> Result<(), String> {
        let id = self.element(css)?;
        let body = json!({ "text": keys });
        http(
            self.port,
            "POST",
            &self.at(&format!("/element/{id}/value")),
            Some(&body),
        )
        .map(|_| ())
    }

    /// Resizes the window.
    pub fn resize(&self, (w, h): (u32, u32)) -> Result<(), String> {
        let body = json!({ "width": w, "height": h });
        http(self.port, "POST", &self.at("/window/rect"), Some(&body)).map(|_| ())
    }

    /// A PNG of the viewport.
    pub fn screenshot(&self) -> Result<Vec<u8>, String> {
        let v = http(self.port, "GET", &self.at("/screenshot"), None)?;
        Ok(base64(v["value"].as_str().unwrap_or_default()))
    }

    /// The browser's console messages since the last call: (level, message).
    pub fn console(&self) -> Result<Vec<(String, String)>, String> {
        let v = http(
            self.port,
            "POST",
            &self.at("/se/log"),
            Some(&json!({"type": "browser"})),
        )?;
        Ok(v["value"]
            .as_array()
            .map(|a| {
                a.iter()
                    .map(|e| {
                        (
                            e["level"].as_str().unwrap_or_default().to_string(),
                            e["message"].as_str().unwrap_or_default().to_string(),
                        )
                    })
                    .collect()
            })
            .unwrap_or_default())
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        if !self.session.is_empty() {
            let _ = http(
                self.port,
                "DELETE",
                &format!("/session/{}", self.session),
                None,
            );
        }
        let _ = self.driver.kill();
        let _ = self.driver.wait();
        let _ = std::fs::remove_dir_all(&self._profile);
    }
}

#[test]
fn base64_reads_what_the_driver_sends() {
    assert_eq!(base64("aGVsbG8="), b"hello");
    assert_eq!(base64("aGVsbG8h"), b"hello!");
    assert_eq!(base64("iVBORw=="), [0x89, b'P', b'N', b'G']);
}
