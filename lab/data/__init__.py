"""Training data from the lab: expert demonstrations and QA samples. Imports nothing heavy."""
