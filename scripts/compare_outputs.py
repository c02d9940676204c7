#!/usr/bin/env python3
"""Compares two output snapshots (scripts/snapshot_outputs.sh), masking only wall-clock fields:
JSON keys and CSV/Markdown columns named *time*/*wall*, the "best" entries that rank them, OMPL log
timing properties and the plan-time box plots. Prints each file that differs otherwise; exit 1 if any.

    python3 scripts/compare_outputs.py BEFORE_DIR AFTER_DIR
"""
import sys,os,re,json,csv,io
A,B=sys.argv[1],sys.argv[2]
TIMEKEY=re.compile(r'(^|_)(time|wall)(_s)?$|wall|plan_time|seconds')
def norm_json(t):
    try: d=json.loads(t.split('\nrc=')[0])
    except Exception: return t
    def f(x):
        if isinstance(x,dict): return {k:('T' if TIMEKEY.search(k) else [e for e in v if not TIMEKEY.search(e)] if k=='best' else f(v)) for k,v in x.items()}
        if isinstance(x,list): return [f(v) for v in x]
        return x
    return json.dumps(f(d),sort_keys=True)
def norm_csv(t):
    rows=list(csv.reader(io.StringIO(t)))
    if not rows: return t
    h=rows[0]; keep=[i for i,c in enumerate(h) if not TIMEKEY.search(c)]
    bi=h.index('best') if 'best' in h else -1
    for r in rows[1:]:
        if 0<=bi<len(r): r[bi]=';'.join(e for e in r[bi].split(';') if not TIMEKEY.search(e))
    return '\n'.join(','.join(r[i] if i<len(r) else '' for i in keep) for r in rows)
def norm_md(t):
    out=[]; hdr=None
    for line in t.split('\n'):
        if line.startswith('|'):
            cells=[c.strip().replace('**','') for c in line.strip('|').split('|')]
            if hdr is None or not cells[0] or set(cells[0])<=set('-: '): 
                if hdr is None or not (set(cells[0])<=set('-: ')): hdr=cells
            keep=[i for i,c in enumerate(hdr) if not re.search(r'time|wall',c,re.I)] if hdr else range(len(cells))
            out.append('|'.join(cells[i] for i in keep if i<len(cells)))
        else:
            hdr=None; out.append(re.sub(r'\d+\.\d+ s','X s',line))
    return '\n'.join(out)
def norm_html(t):
    # summary.html holds summary.md's tables as <tr> rows: compare them as the Markdown would be.
    lines=[]
    for l in t.split('\n'):
        if l.startswith('<tr>'):
            cells=[re.sub(r'<[^>]+>','',c) for c in re.findall(r'<t[hd]>(.*?)</t[hd]>',l)]
            l='|'+'|'.join(cells)+'|'
        lines.append(l)
    return norm_md('\n'.join(lines))
def norm_log(t):
    lines=t.split('\n'); out=[]; props=None; i=0
    while i<len(lines):
        l=lines[i]
        if l.startswith('Starting at') or 'seconds spent' in l: i+=1; continue
        m=re.match(r'(\d+) properties for each run',l)
        if m:
            n=int(m.group(1)); props=[lines[i+1+k].split()[0] for k in range(n)]
            out+=lines[i:i+1+n]; i+=1+n; continue
        if props and l.count(';')>=len(props):
            f=l.split(';')
            out.append(';'.join('T' if k<len(props) and TIMEKEY.search(props[k]) else v for k,v in enumerate(f))); i+=1; continue
        if re.match(r'\d+ runs$',l) is None and props and l.strip()=='.' : props=None
        out.append(l); i+=1
    return '\n'.join(out)
def norm_txt(t): t=re.sub(r'/tmp/\w+','DIR',t); return re.sub(r'\d+\.\d+ s\b','X s',re.sub(r'outputs in \S+','outputs in X',t))
bad=0; n=0
for root,_,files in os.walk(A):
    for fn in files:
        pa=os.path.join(root,fn); rel=os.path.relpath(pa,A); pb=os.path.join(B,rel); n+=1
        if fn=='swarmform-files.txt': n-=1; continue  # the manifest: which files were written is compared file by file
        if not os.path.exists(pb): print('missing',rel); bad+=1; continue
        a=open(pa,'rb').read(); b=open(pb,'rb').read()
        if a==b: continue
        if 'plan_time' in fn and fn.endswith(('.png', '.svg', '.pdf')): continue  # plots of wall-clock planning times
        ta,tb=a.decode(errors='replace'),b.decode(errors='replace')
        if fn.endswith('.json') or (fn.endswith('.stdout') and ta.lstrip().startswith('{')): f=norm_json
        elif fn.endswith('.csv'): f=norm_csv
        elif fn.endswith('.md'): f=norm_md
        elif fn.endswith('.log'): f=norm_log
        elif fn.endswith('.html'): f=norm_html
        else: f=norm_txt
        if fn=='plan.json': f=lambda t: norm_json(t.split('rc=')[0])
        if f(ta)!=f(tb): print('DIFF',rel); bad+=1
print(f'{n} files compared, {bad} differ beyond wall-clock fields')
sys.exit(1 if bad else 0)
