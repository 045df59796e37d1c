"""carebook.ui — drawing and interaction: plan figures, live plan trees, ipywidgets
forms and meshcat 3D views.  Only notebooks and the CLI import it; it is the one room
where matplotlib, ipywidgets and meshcat are imported.
"""
