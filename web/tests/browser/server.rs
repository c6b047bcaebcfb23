//! A tiny HTTP/1.1 server on 127.0.0.1: the built book's files, the check page's fixtures, and
//! the pages' reports (POST /report), handed to the test through a channel.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{Shutdown, TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

/// The largest request body taken: a report is a few hundred bytes.
const MAX_BODY: usize = 1 << 20;

/// A running server; dropping it stops the accept loop.
pub struct Server {
    /// The port it listens on, on 127.0.0.1.
    pub port: u16,
    /// The bodies POSTed to /report, in arrival order.
    pub reports: Receiver<String>,
    /// Every path answered 404 so far, so a page's missing file is named when it times out.
    pub missing: Arc<Mutex<Vec<String>>>,
    stop: Arc<AtomicBool>,
    accept: Option<JoinHandle<()>>,
}

/// Where the server finds what it serves.
#[derive(Clone)]
struct Roots {
    site: PathBuf,
    fixtures: PathBuf,
}

impl Server {
    /// Serves `site` at / and `fixtures` at /fixtures/ on a free port of 127.0.0.1.
    pub fn start(site: &Path, fixtures: &Path) -> Server {
        // Port 0: the system picks a free one, so parallel runs never collide.
        let listener = TcpListener::bind("127.0.0.1:0").expect("binding 127.0.0.1");
        let port = listener.local_addr().unwrap().port();
        let roots = Roots {
            site: site.to_owned(),
            fixtures: fixtures.to_owned(),
        };
        let (sender, reports) = channel();
        let missing = Arc::new(Mutex::new(Vec::new()));
        let stop = Arc::new(AtomicBool::new(false));
        let accept = {
            let (missing, stop) = (missing.clone(), stop.clone());
            std::thread::spawn(move || {
                for stream in listener.incoming() {
                    if stop.load(Ordering::SeqCst) {
                        break;
                    }
                    let Ok(stream) = stream else { continue };
                    let (roots, sender, missing) = (roots.clone(), sender.clone(), missing.clone());
                    // A thread per connection: a browser opens several at once and may hold
                    // one idle while it fetches on another.
                    std::thread::spawn(move || serve(stream, &roots, &sender, &missing));
                }
            })
        };
        Server {
            port,
            reports,
            missing,
            stop,
            accept: Some(accept),
        }
    }

    /// The address of `path_and_query` (which starts with /) on this server.
    pub fn url(&self, path_and_query: &str) -> String {
        format!("http://127.0.0.1:{}{path_and_query}", self.port)
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        // The accept loop blocks in accept(): one connection of our own wakes it to see `stop`.
        let _ = TcpStream::connect(("127.0.0.1", self.port));
        if let Some(accept) = self.accept.take() {
            let _ = accept.join();
        }
    }
}

/// A request as far as this server reads it.
#[derive(Debug, PartialEq)]
struct Request {
    method: String,
    path: String,
    body: Vec<u8>,
}

/// Answers the requests of one connection until the client closes it or one fails to parse.
fn serve(stream: TcpStream, roots: &Roots, reports: &Sender<String>, missing: &Mutex<Vec<String>>) {
    let mut reader = BufReader::new(stream.try_clone().expect("cloning a socket"));
    let mut writer = stream;
    while let Some(request) = read_request(&mut reader) {
        let (status, kind, body) = respond(&request, roots, reports);
        if status == 404 {
            missing.lock().unwrap().push(request.path.clone());
        }
        let head = format!(
            "HTTP/1.1 {status} {}\r\nContent-Type: {kind}\r\nContent-Length: {}\r\n\
             Cache-Control: no-store\r\n\r\n",
            reason(status),
            body.len()
        );
        if writer.write_all(head.as_bytes()).is_err() || writer.write_all(&body).is_err() {
            break;
        }
    }
    let _ = writer.shutdown(Shutdown::Both);
}

/// Reads one request: the request line, the headers, and a body of `Content-Length` bytes.
fn read_request(reader: &mut impl BufRead) -> Option<Request> {
    let mut line = String::new();
    reader.read_line(&mut line).ok()?;
    let mut words = line.split_whitespace();
    let method = words.next()?.to_owned();
    let target = words.next()?;
    // The query string changes what the page does, never which file is served.
    let path = target.split(['?', '#']).next().unwrap_or("/").to_owned();
    let mut length = 0;
    loop {
        let mut header = String::new();
        if reader.read_line(&mut header).ok()? == 0 {
            return None;
        }
        let header = header.trim_end();
        if header.is_empty() {
            break;
        }
        if let Some((name, value)) = header.split_once(':')
            && name.eq_ignore_ascii_case("content-length")
        {
            length = value.trim().parse().ok()?;
        }
    }
    if length > MAX_BODY {
        return None;
    }
    let mut body = vec![0; length];
    reader.read_exact(&mut body).ok()?;
    Some(Request { method, path, body })
}

/// The status, content type and body answering `request`.
fn respond(
    request: &Request,
    roots: &Roots,
    reports: &Sender<String>,
) -> (u16, &'static str, Vec<u8>) {
    let not_found = (404, "text/plain", b"not found\n".to_vec());
    match (request.method.as_str(), request.path.as_str()) {
        ("POST", "/report") => {
            let body = String::from_utf8_lossy(&request.body).into_owned();
            // The test may have stopped listening after a timeout; the page needs no answer then.
            let _ = reports.send(body);
            (204, "text/plain", Vec::new())
        }
        ("GET" | "HEAD", path) => {
            let Some(file) = file_for(path, roots) else {
                return not_found;
            };
            match std::fs::read(&file) {
                Ok(bytes) if request.method == "GET" => (200, content_type(&file), bytes),
                Ok(_) => (200, content_type(&file), Vec::new()),
                Err(_) => not_found,
            }
        }
        _ => not_found,
    }
}

/// The file a GET of `path` serves: under /fixtures/ the fixtures, else the site, a folder's
/// index.html for a folder; nothing for a path that would climb out of its root.
fn file_for(path: &str, roots: &Roots) -> Option<PathBuf> {
    let (root, rest) = match path.strip_prefix("/fixtures/") {
        Some(rest) => (&roots.fixtures, rest),
        None => (&roots.site, path.trim_start_matches('/')),
    };
    let rest = percent_decode(rest)?;
    let relative = Path::new(&rest);
    if !relative
        .components()
        .all(|c| matches!(c, Component::Normal(_)))
    {
        return None;
    }
    let file = root.join(relative);
    Some(if file.is_dir() {
        file.join("index.html")
    } else {
        file
    })
}

/// `%20` and the like decoded; None for a malformed escape or bytes that are not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The content type of a file, by its extension; `application/wasm` lets the browser compile
/// the module while it streams in.
fn content_type(file: &Path) -> &'static str {
    match file.extension().and_then(|e| e.to_str()).unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "json" | "map" => "application/json",
        "wasm" => "application/wasm",
        "png" => "image/png",
        "svg" => "image/svg+xml",
        "woff" => "font/woff",
        "woff2" => "font/woff2",
        "ttf" => "font/ttf",
        "ico" => "image/x-icon",
        "txt" | "ppm" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        204 => "No Content",
        _ => "Not Found",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A site and a fixtures folder with one file each, in a fresh folder.
    fn roots(name: &str) -> PathBuf {
        let dir = crate::scratch::dir(name);
        std::fs::create_dir_all(dir.join("site/live")).unwrap();
        std::fs::create_dir_all(dir.join("fixtures")).unwrap();
        std::fs::write(dir.join("site/index.html"), "<p>home</p>").unwrap();
        std::fs::write(dir.join("site/live/a b.wasm"), b"\0asm").unwrap();
        std::fs::write(dir.join("fixtures/x.ppm"), "P3\n1 1\n255\n1 2 3\n").unwrap();
        std::fs::write(dir.join("secret"), "outside").unwrap();
        dir
    }

    /// One request on a fresh connection: the status line, the headers and the body.
    fn ask(port: u16, request: &str) -> (String, String, Vec<u8>) {
        let mut stream = TcpStream::connect(("127.0.0.1", port)).unwrap();
        stream.write_all(request.as_bytes()).unwrap();
        stream.shutdown(Shutdown::Write).unwrap();
        let mut answer = Vec::new();
        stream.read_to_end(&mut answer).unwrap();
        let split = answer.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
        let head = String::from_utf8(answer[..split].to_vec()).unwrap();
        let (status, headers) = head.split_once("\r\n").unwrap();
        (
            status.to_owned(),
            headers.to_owned(),
            answer[split + 4..].to_vec(),
        )
    }

    #[test]
    fn it_serves_files_fixtures_and_reports_and_nothing_else() {
        let dir = roots("server");
        let server = Server::start(&dir.join("site"), &dir.join("fixtures"));

        let (status, headers, body) = ask(server.port, "GET /?x=1 HTTP/1.1\r\n\r\n");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert!(headers.contains("Content-Type: text/html"), "{headers}");
        assert_eq!(body, b"<p>home</p>");

        let (status, headers, body) = ask(server.port, "GET /live/a%20b.wasm HTTP/1.1\r\n\r\n");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert!(
            headers.contains("Content-Type: application/wasm"),
            "{headers}"
        );
        assert_eq!(body, b"\0asm");

        let (status, _, body) = ask(server.port, "GET /fixtures/x.ppm HTTP/1.1\r\n\r\n");
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert_eq!(body, b"P3\n1 1\n255\n1 2 3\n");

        for refused in [
            "GET /nothing.html HTTP/1.1\r\n\r\n",
            "GET /../secret HTTP/1.1\r\n\r\n",
            "GET /%2e%2e/secret HTTP/1.1\r\n\r\n",
            "GET /fixtures/../../secret HTTP/1.1\r\n\r\n",
            "DELETE /index.html HTTP/1.1\r\n\r\n",
            "POST /elsewhere HTTP/1.1\r\nContent-Length: 2\r\n\r\n{}",
        ] {
            assert_eq!(
                ask(server.port, refused).0,
                "HTTP/1.1 404 Not Found",
                "{refused}"
            );
        }
        assert_eq!(server.missing.lock().unwrap().len(), 6);

        let report = r#"{"page":"ch01-output-image","done":true}"#;
        let post = format!(
            "POST /report HTTP/1.1\r\nContent-length: {}\r\n\r\n{report}",
            report.len()
        );
        assert_eq!(ask(server.port, &post).0, "HTTP/1.1 204 No Content");
        let got = server
            .reports
            .recv_timeout(std::time::Duration::from_secs(5));
        assert_eq!(got.as_deref(), Ok(report));
    }

    #[test]
    fn one_connection_carries_several_requests() {
        let dir = roots("keep-alive");
        let server = Server::start(&dir.join("site"), &dir.join("fixtures"));
        let two = "GET /index.html HTTP/1.1\r\n\r\nGET /fixtures/x.ppm HTTP/1.1\r\n\r\n";
        let mut stream = TcpStream::connect(("127.0.0.1", server.port)).unwrap();
        stream.write_all(two.as_bytes()).unwrap();
        stream.shutdown(Shutdown::Write).unwrap();
        let mut answer = String::new();
        stream.read_to_string(&mut answer).unwrap();
        assert_eq!(answer.matches("HTTP/1.1 200 OK").count(), 2, "{answer}");
        assert!(answer.ends_with("1 2 3\n"), "{answer}");
    }
}
