# Bad dataset for tests/test_dataset.cpp: a format this reader does not know (the keys may differ too)
format_version: 2
source: a future writer
streams: {radar: radar.parquet}
