//! `timeseries.csv` formatted and written on a second thread while the simulation runs
//! (or `timeseries.arrow`, the same rows as numbers, `super::arrow_writer`).
//! The run hands each row's numbers over ([`Row`]: the time, the inputs the model saw and
//! a copy of the outputs, a few hundred bytes, in batches of [`BATCH`]) and goes on
//! stepping; the writer thread picks each column's value out of the row, formats it with
//! [`write_f64`] and writes it through the staged file. Formatting is a fifth of a default
//! run's instructions: on two cores it leaves the simulation's path (on one, it costs
//! what it did). The bytes are those the run's own thread wrote before: the same numbers
//! through the same function, in the same order.
//!
//! A value equal (bit for bit) to the one its column had in the row before is not
//! formatted again: its text is kept per column (inputs, flags, the layer, stabilizer
//! forces and more stay the same for most rows).
//!
//! Memory stays bounded: at most [`IN_FLIGHT`] batches wait for the writer, then the run
//! waits; emptied batches go back to the run, so the rows allocate nothing after the
//! first few batches. A write error stops the writer; the run's next hand-over returns
//! it (naming the file), and a failed run closes the thread before the staged file is
//! removed.

use super::output::{write_f64, Staged};
use crate::error::{io_err, Error};
use crate::outputs::Outputs;
use crate::variables::{self, InputId, Variable};
use std::io::Write;
use std::path::PathBuf;
use std::sync::mpsc::{self, Receiver, Sender, SyncSender};
use std::thread::JoinHandle;

/// One row's numbers, as the simulation had them at the row's time.
#[derive(Debug, Clone, Copy)]
pub struct Row {
    /// Time, s.
    pub time: f64,
    /// The inputs the model saw at `time`: hookload (N), top-drive speed (rad/s).
    pub inputs: [f64; crate::variables::INPUTS],
    /// The outputs at `time`.
    pub outputs: Outputs,
}

/// Rows handed over at once (a thread switch per row would cost more than the row).
pub const BATCH: usize = 128;
/// Batches waiting for the writer at most, before the run waits for it.
pub const IN_FLIGHT: usize = 8;

/// The run's end of the writer thread.
pub struct RowWriter {
    /// The rows not yet handed over.
    batch: Vec<Row>,
    /// Full batches to the writer (None once finished).
    full: Option<SyncSender<Vec<Row>>>,
    /// Emptied batches back from the writer.
    empty: Receiver<Vec<Row>>,
    /// The writer; it gives the staged file back, or the error that stopped it.
    thread: Option<JoinHandle<Result<Staged, Error>>>,
    /// The file's final path, for an error of the thread itself.
    target: PathBuf,
}

/// What the writer thread writes the rows as.
pub enum Sink {
    /// CSV text (the header already written).
    Csv,
    /// An Arrow IPC file of this schema ([`super::arrow_writer::schema`]).
    Arrow(arrow_schema::Schema),
}

impl RowWriter {
    /// Starts the writer thread on `file` for `columns` after the time, as `sink`.
    pub fn start(file: Staged, columns: &[Column], sink: Sink) -> Result<RowWriter, Error> {
        let target = file.target().to_path_buf();
        let columns = columns.to_vec();
        let (full_tx, full_rx) = mpsc::sync_channel(IN_FLIGHT);
        let (empty_tx, empty_rx) = mpsc::channel();
        let name = target
            .file_name()
            .map_or("timeseries".into(), |n| n.to_string_lossy().into_owned());
        let thread = std::thread::Builder::new()
            .name(name)
            .spawn(move || match sink {
                Sink::Csv => write_rows(file, &columns, full_rx, empty_tx),
                Sink::Arrow(schema) => {
                    super::arrow_writer::write_rows(file, &columns, schema, full_rx, empty_tx)
                }
            })
            .map_err(|e| io_err(&target, format!("cannot start the writer thread: {e}")))?;
        Ok(RowWriter {
            batch: Vec::with_capacity(BATCH),
            full: Some(full_tx),
            empty: empty_rx,
            thread: Some(thread),
            target,
        })
    }

    /// Queues one row (handed over with its batch).
    #[inline]
    pub fn push(&mut self, row: Row) -> Result<(), Error> {
        self.batch.push(row);
        if self.batch.len() >= BATCH {
            self.hand_over()?;
        }
        Ok(())
    }

    /// Hands the batch to the writer and starts the next one in an emptied batch.
    fn hand_over(&mut self) -> Result<(), Error> {
        let next = self
            .empty
            .try_recv()
            .unwrap_or_else(|_| Vec::with_capacity(BATCH));
        let full = std::mem::replace(&mut self.batch, next);
        let sent = self.full.as_ref().map(|tx| tx.send(full).is_ok());
        if sent == Some(true) {
            return Ok(());
        }
        // The writer stopped: its result says why.
        self.full = None;
        Err(match self.join() {
            Err(e) => e,
            Ok(_) => io_err(&self.target, "the writer thread stopped early"),
        })
    }

    /// Hands over the last rows, waits for the writer and gives the staged file back
    /// (flushed by [`super::output::commit`]).
    pub fn finish(mut self) -> Result<Staged, Error> {
        if !self.batch.is_empty() {
            self.hand_over()?;
        }
        self.full = None;
        self.join()
    }

    fn join(&mut self) -> Result<Staged, Error> {
        let Some(thread) = self.thread.take() else {
            return Err(io_err(&self.target, "the writer thread was already joined"));
        };
        match thread.join() {
            Ok(result) => result,
            Err(p) => Err(io_err(
                &self.target,
                format!(
                    "the writer thread failed: {}",
                    crate::error::panic_text(p.as_ref())
                ),
            )),
        }
    }
}

impl Drop for RowWriter {
    /// A run that failed: the channel closes, the writer ends, its staged file is dropped
    /// (and removed) on that thread before this returns.
    fn drop(&mut self) {
        self.full = None;
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// The text of one column's last value.
#[derive(Clone, Copy)]
struct Kept {
    /// The value's bits (a NaN's payload included).
    bits: u64,
    /// Its text's length in `text` (0: nothing kept yet).
    len: u8,
    /// Its text ([`write_f64`] writes at most 24 bytes).
    text: [u8; 32],
}

impl Kept {
    const NONE: Kept = Kept {
        bits: 0,
        len: 0,
        text: [0; 32],
    };

    /// Writes `x`: the kept text if `x` is the kept value, else `x` formatted (and kept).
    #[inline]
    fn write(&mut self, w: &mut impl Write, x: f64) -> std::io::Result<()> {
        let bits = x.to_bits();
        if self.len == 0 || bits != self.bits {
            let mut room: &mut [u8] = &mut self.text;
            write_f64(&mut room, x)?;
            let left = room.len();
            self.len = (self.text.len() - left) as u8;
            self.bits = bits;
        }
        w.write_all(&self.text[..self.len as usize])
    }
}

/// The writer thread: every batch's rows into `csv`, each batch back to the run once
/// written.
fn write_rows(
    mut csv: Staged,
    columns: &[Column],
    full: Receiver<Vec<Row>>,
    empty: Sender<Vec<Row>>,
) -> Result<Staged, Error> {
    let mut kept = vec![Kept::NONE; columns.len()];
    let target = csv.target().to_path_buf();
    for mut batch in full {
        let w = csv.writer();
        for row in &batch {
            write_row(w, columns, &mut kept, row).map_err(|e| io_err(&target, e))?;
        }
        batch.clear();
        // The run may have finished and dropped its end: the batch is then freed here.
        let _ = empty.send(batch);
    }
    Ok(csv)
}

/// One CSV line: the time, then each column's value.
fn write_row(
    w: &mut impl Write,
    columns: &[Column],
    kept: &mut [Kept],
    row: &Row,
) -> std::io::Result<()> {
    write_f64(w, row.time)?;
    for (c, k) in columns.iter().zip(kept.iter_mut()) {
        w.write_all(b",")?;
        k.write(w, c.value(row))?;
    }
    w.write_all(b"\n")
}

/// One column of timeseries.csv after `time`.
#[derive(Clone, Copy)]
pub enum Column {
    /// An input, as the model saw it at the row's time.
    Input(InputId, &'static Variable),
    /// An output.
    Output(&'static Variable),
}

impl Column {
    /// The FMI variable.
    pub fn variable(&self) -> &'static Variable {
        match self {
            Column::Input(_, v) | Column::Output(v) => v,
        }
    }
    /// The column's value in a row.
    #[inline]
    pub fn value(&self, row: &Row) -> f64 {
        match *self {
            Column::Input(id, _) => row.inputs[id as usize],
            Column::Output(v) => variables::output_value(v, &row.outputs),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::simulate::columns;

    /// Rows of every column kind, with values that repeat from row to row (the kept
    /// texts), change sign, are zero of either sign, huge, tiny or not finite: the
    /// thread's file equals the lines formatted directly, value by value, with
    /// [`write_f64`], over more rows than a batch and batches in flight hold.
    #[test]
    fn the_threaded_file_is_the_direct_formatting_byte_for_byte() {
        let cols = columns(&[]).unwrap();
        let dir = std::env::temp_dir().join(format!("drillsim-csv-writer-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let target = dir.join("t.csv");
        let csv = Staged::create(&target).unwrap();
        let mut writer = RowWriter::start(csv, &cols, Sink::Csv).unwrap();
        let specials = [
            0.0,
            -0.0,
            1.0,
            1e16,
            2.5e-7,
            f64::INFINITY,
            f64::NAN,
            -1e300,
        ];
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut expected = Vec::new();
        let rows = BATCH * (IN_FLIGHT + 3) + 17;
        let mut outputs = Outputs::default();
        for k in 0..rows {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            // Every 5th row changes every output; the others change a few.
            let x = f64::from_bits(seed >> 2) * if seed & 1 == 0 { 1.0 } else { -1.0 };
            if k % 5 == 0 {
                outputs.bit_rop = x;
                outputs.wob = specials[k % specials.len()];
                outputs.stuck = seed & 2 == 0;
                outputs.layer = (seed % 7) as i32 - 1;
                outputs.pipe.twist = x * 1e-9;
            } else {
                outputs.bit_speed = (k as f64) * 0.1;
            }
            let row = Row {
                time: k as f64 * 0.01,
                inputs: [420e3, specials[(k / 3) % specials.len()], 0.0],
                outputs,
            };
            let mut line = Vec::new();
            write_f64(&mut line, row.time).unwrap();
            for c in &cols {
                line.push(b',');
                write_f64(&mut line, c.value(&row)).unwrap();
            }
            line.push(b'\n');
            expected.extend_from_slice(&line);
            writer.push(row).unwrap();
        }
        let staged = writer.finish().unwrap();
        crate::cli::output::commit(vec![staged]).unwrap();
        let written = std::fs::read(&target).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(written.len(), expected.len());
        assert!(written == expected, "the files differ");
    }
}
