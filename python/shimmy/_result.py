"""_result.py: what every result shares: to_pandas() of its columns."""


class Result:
    """A study's result: fields of numpy arrays (see the class's doc);
    columns() gives them as a flat table (one row per point, or per point
    and start), to_pandas() that table as a DataFrame (needs pandas)."""

    def columns(self):
        raise NotImplementedError

    def to_pandas(self):
        """The columns() table as a pandas DataFrame (pandas is optional:
        ImportError if it is not installed)."""
        import pandas as pd
        return pd.DataFrame(self.columns())
