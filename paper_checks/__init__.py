"""Paper checks: the claims of Schöllmann, PRE 59, 889 (1999) as data, judged against our reductions.

claims.yaml lists the claims; quantities/ computes each claim's number from results/;
relations.py judges it; report.py writes results/checks.{json,md}.
"""
