"""Workflow-time code: run planning (plan.py: config -> runs and study points) and the results
page (page.py). Imported by workflow/rules/*.smk and workflow/scripts/ as `workflow.lib.<name>`
(the repository root on sys.path); the analysis package (shearcell_analysis/) never imports it.
Editing these files re-plans or redraws the page; it re-reduces nothing."""
