//! `timeseries.arrow` (`drillsim simulate --format arrow`): the rows of `timeseries.csv` as
//! an Arrow IPC file (Feather version 2), written by the `arrow-ipc` crate on the writer
//! thread of [`super::csv_writer`]. One `Float64` column per CSV column, in its order, each
//! with its SI unit as the field's `unit` metadata (the units sidecar is written too); the
//! numbers are the rows' own, so a reader gets every bit the CSV's shortest round-trip
//! digits stand for, without parsing text. Rows go out in record batches of
//! [`ROWS_PER_BATCH`], so memory stays bounded however long the run.

use super::csv_writer::{Column, Row};
use super::output::Staged;
use crate::error::{io_err, Error};
use arrow_array::{ArrayRef, Float64Array, RecordBatch};
use arrow_ipc::writer::FileWriter;
use arrow_schema::{DataType, Field, Schema};
use std::collections::HashMap;
use std::sync::mpsc::{Receiver, Sender};
use std::sync::Arc;

/// Rows per record batch: 8 Ki rows of the default 47 columns are 3 MiB of numbers, which
/// the allocator hands back batch after batch (64 Ki rows, fresh pages each batch, cost
/// more system time than the formatting saved).
pub const ROWS_PER_BATCH: usize = 1 << 13;

/// The file's schema: `time` (s), then each column under its FMI name, with its SI unit
/// `unit(column)` as the field's `unit` metadata.
pub fn schema(columns: &[Column], unit: impl Fn(&Column) -> &'static str) -> Schema {
    let field = |name: &str, unit: &str| {
        Field::new(name, DataType::Float64, false)
            .with_metadata(HashMap::from([("unit".to_string(), unit.to_string())]))
    };
    let fields: Vec<Field> = std::iter::once(field("time", "s"))
        .chain(columns.iter().map(|c| field(c.variable().name, unit(c))))
        .collect();
    Schema::new(fields)
}

/// The writer thread's work for an Arrow file: every batch's rows into the columns, a
/// record batch written whenever [`ROWS_PER_BATCH`] rows are in, each row batch back to
/// the run once taken.
pub(super) fn write_rows(
    mut file: Staged,
    columns: &[Column],
    schema: Schema,
    full: Receiver<Vec<Row>>,
    empty: Sender<Vec<Row>>,
) -> Result<Staged, Error> {
    let target = file.target().to_path_buf();
    let err = |e: arrow_schema::ArrowError| io_err(&target, e);
    let schema = Arc::new(schema);
    let mut writer = FileWriter::try_new(file.writer(), &schema).map_err(err)?;
    let mut values = vec![Vec::with_capacity(ROWS_PER_BATCH); columns.len() + 1];
    for mut batch in full {
        for row in &batch {
            values[0].push(row.time);
            for (c, v) in columns.iter().zip(&mut values[1..]) {
                v.push(c.value(row));
            }
        }
        batch.clear();
        // The run may have finished and dropped its end: the batch is then freed here.
        let _ = empty.send(batch);
        if values[0].len() >= ROWS_PER_BATCH {
            write_batch(&mut writer, &schema, &mut values).map_err(err)?;
        }
    }
    if !values[0].is_empty() {
        write_batch(&mut writer, &schema, &mut values).map_err(err)?;
    }
    writer.finish().map_err(err)?;
    drop(writer);
    Ok(file)
}

/// The rows gathered so far as one record batch (the columns' vectors handed over, new
/// ones started).
fn write_batch<W: std::io::Write>(
    writer: &mut FileWriter<W>,
    schema: &Arc<Schema>,
    values: &mut [Vec<f64>],
) -> Result<(), arrow_schema::ArrowError> {
    let arrays: Vec<ArrayRef> = values
        .iter_mut()
        .map(|v| {
            let taken = std::mem::replace(v, Vec::with_capacity(ROWS_PER_BATCH));
            Arc::new(Float64Array::from(taken)) as ArrayRef
        })
        .collect();
    writer.write(&RecordBatch::try_new(schema.clone(), arrays)?)
}

#[cfg(test)]
mod tests {
    use super::super::csv_writer::{RowWriter, Sink};
    use super::*;
    use crate::cli::simulate::columns;
    use crate::outputs::Outputs;
    use arrow_array::Array;

    /// More rows than a record batch holds, with signed zeros, infinities and a NaN with a
    /// payload: read back (arrow-ipc's reader), every number is the row's, bit for bit,
    /// in two record batches, under the columns' names and units.
    #[test]
    fn the_file_reads_back_every_rows_bits() {
        let cols = columns(&[]).unwrap();
        let dir = std::env::temp_dir().join(format!("drillsim-arrow-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let target = dir.join("t.arrow");
        let file = Staged::create(&target).unwrap();
        let unit = |c: &Column| c.variable().unit;
        let sink = Sink::Arrow(schema(&cols, unit));
        let mut writer = RowWriter::start(file, &cols, sink).unwrap();
        let specials = [
            0.0,
            -0.0,
            f64::INFINITY,
            -1e-310,
            f64::from_bits(0x7ff8_0000_dead_beef),
        ];
        let rows = ROWS_PER_BATCH + 77;
        let mut sent = Vec::new();
        let mut outputs = Outputs::default();
        for k in 0..rows {
            outputs.bit_rop = specials[k % specials.len()];
            outputs.wob = k as f64 * 0.5;
            let row = Row {
                time: k as f64 * 1e-3,
                inputs: [420e3, -(k as f64), 0.0],
                outputs,
            };
            sent.push(row);
            writer.push(row).unwrap();
        }
        let staged = writer.finish().unwrap();
        crate::cli::output::commit(vec![staged]).unwrap();
        let reader =
            arrow_ipc::reader::FileReader::try_new(std::fs::File::open(&target).unwrap(), None)
                .unwrap();
        assert_eq!(reader.num_batches(), 2);
        let read_schema = reader.schema();
        let batches: Vec<RecordBatch> = reader.map(|b| b.unwrap()).collect();
        std::fs::remove_dir_all(&dir).unwrap();
        for (j, field) in read_schema.fields().iter().enumerate() {
            let expected_unit = if j == 0 {
                "s"
            } else {
                cols[j - 1].variable().unit
            };
            assert_eq!(field.metadata()["unit"], expected_unit);
            let mut i = 0;
            for batch in &batches {
                let column = batch
                    .column(j)
                    .as_any()
                    .downcast_ref::<Float64Array>()
                    .unwrap();
                assert_eq!(column.null_count(), 0);
                for &x in column.values().iter() {
                    let want = if j == 0 {
                        sent[i].time
                    } else {
                        cols[j - 1].value(&sent[i])
                    };
                    assert_eq!(x.to_bits(), want.to_bits(), "{} row {i}", field.name());
                    i += 1;
                }
            }
            assert_eq!(i, rows);
        }
    }
}
