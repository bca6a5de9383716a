//! Checks of a Parquet footer that the `parquet` crate leaves to its
//! caller: `ColumnChunkMetaData::byte_range` panics on a negative column
//! start or size ("column start and length should not be negative",
//! documented under *Panics* in parquet 60), and the readers call it for
//! every column chunk they decode. A corrupt footer must be an error naming
//! the file instead (found by fuzzing, `docs/validation.md`, "Fuzzing").

use parquet::file::metadata::ParquetMetaData;

/// Every column chunk of every row group lies inside the file of
/// `file_len` bytes, and no row group has a negative row count; the first
/// that does not is described.
pub fn check_chunks(meta: &ParquetMetaData, file_len: u64) -> Result<(), String> {
    for (rg, group) in meta.row_groups().iter().enumerate() {
        if group.num_rows() < 0 {
            return Err(format!(
                "row group {rg} has a negative row count ({})",
                group.num_rows()
            ));
        }
        for column in group.columns() {
            let start = column
                .dictionary_page_offset()
                .unwrap_or_else(|| column.data_page_offset());
            let len = column.compressed_size();
            let inside = u64::try_from(start)
                .ok()
                .zip(u64::try_from(len).ok())
                .and_then(|(s, l)| s.checked_add(l))
                .is_some_and(|end| end <= file_len);
            if !inside {
                return Err(format!(
                    "row group {rg}, column `{}`: the chunk at byte {start} of {len} bytes \
                     lies outside the file of {file_len} bytes",
                    column.column_path().string()
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check_chunks;
    use parquet::file::metadata::{
        ColumnChunkMetaData, FileMetaData, ParquetMetaData, RowGroupMetaData,
    };
    use parquet::schema::parser::parse_message_type;
    use parquet::schema::types::SchemaDescriptor;
    use std::sync::Arc;

    /// One row group of `rows` rows, one column chunk at `start` of `len` bytes.
    fn footer(rows: i64, start: i64, len: i64) -> ParquetMetaData {
        let schema = parse_message_type("message m { required double time; }").unwrap();
        let descr = Arc::new(SchemaDescriptor::new(Arc::new(schema)));
        let column = ColumnChunkMetaData::builder(descr.column(0))
            .set_data_page_offset(start)
            .set_total_compressed_size(len)
            .build()
            .unwrap();
        let group = RowGroupMetaData::builder(descr.clone())
            .set_num_rows(rows)
            .set_column_metadata(vec![column])
            .build()
            .unwrap();
        ParquetMetaData::new(
            FileMetaData::new(1, rows, None, None, descr, None),
            vec![group],
        )
    }

    #[test]
    fn a_chunk_inside_the_file_passes() {
        assert_eq!(check_chunks(&footer(10, 4, 96), 100), Ok(()));
        assert_eq!(check_chunks(&footer(0, 4, 0), 4), Ok(()));
    }

    #[test]
    fn a_negative_start_or_size_is_an_error_not_a_panic() {
        // The fuzzed footer of tests/data/fuzz/sections_negative_chunk.parquet
        // had one; `byte_range` asserts on it.
        let e = check_chunks(&footer(10, -3, 96), 1000).unwrap_err();
        assert!(e.contains("column `time`") && e.contains("byte -3"), "{e}");
        assert!(check_chunks(&footer(10, 4, -1), 1000).is_err());
    }

    #[test]
    fn a_chunk_past_the_end_or_a_negative_row_count_is_an_error() {
        let e = check_chunks(&footer(10, 4, 97), 100).unwrap_err();
        assert!(e.contains("outside the file of 100 bytes"), "{e}");
        assert!(check_chunks(&footer(10, i64::MAX, 1), 1000).is_err());
        let e = check_chunks(&footer(-1, 4, 10), 100).unwrap_err();
        assert!(e.contains("negative row count"), "{e}");
    }
}
