"""urr2rru: a reproducible companion to Wang & Zhang (2018), kinematics of the
redundantly actuated 2URR-2RRU parallel mechanism."""

__version__ = "0.1.0"
